// Obstacle queries per UAV per step with 10, 100 and 10 000 buildings at the
// town's density (scenarios/town.yaml: about one building per 8 000 m^2; a
// third each L-shaped prisms, rotated boxes as prisms, and cylinders; 8-30 m
// across, 10-58 m tall). 1 000 UAVs at random in the town at 5-60 m.
// Three costs, each per UAV: the obstacle part of the APF field (eqs. 7-12:
// every building within d0 = 5 m), the safety layer's whole step (moves of
// L = 0.5 m towards random goals) and the UAV-in-building count. Below 16
// buildings a query scans all of them; from 16 on the 2-D grid keeps it local.
// Run through scripts/bench.sh, which writes CSV under bench/results/.
#include "swarmtrack/planning/forces.hpp"
#include "swarmtrack/planning/safety.hpp"
#include "swarmtrack/world/cell_list.hpp"
#include "swarmtrack/world/collisions.hpp"
#include "swarmtrack/world/obstacle.hpp"

#include "swarmtrack/core/rng.hpp"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace {

using namespace swarmtrack;

constexpr double kAreaPerBuilding = 8000.0;  // m^2
constexpr int kUavs = 1000;

struct Town {
  Obstacles buildings;
  Points uavs;
  Points next;  // each UAV 0.5 m on towards a random heading
  double side = 0.0;
};

Obstacle building(Rng& rng, const Vec2& c) {
  const double angle = rng.uniform(0.0, std::numbers::pi);
  const double top = rng.uniform(10.0, 58.0);
  const auto place = [&](std::vector<Vec2> corners) {
    const double co = std::cos(angle), si = std::sin(angle);
    for (Vec2& v : corners) v = c + Vec2(co * v.x() - si * v.y(), si * v.x() + co * v.y());
    return corners;
  };
  switch (rng.uniformIndex(3)) {
    case 0: {
      const double a = rng.uniform(15, 30), b = rng.uniform(15, 30), t = rng.uniform(6, 10);
      return Obstacle::prism(place({Vec2(0, 0), Vec2(a, 0), Vec2(a, t), Vec2(t, t), Vec2(t, b), Vec2(0, b)}), 0.0, top);
    }
    case 1: {
      const double w = rng.uniform(8, 30), d = rng.uniform(8, 20);
      return Obstacle::prism(
          place({Vec2(-w / 2, -d / 2), Vec2(w / 2, -d / 2), Vec2(w / 2, d / 2), Vec2(-w / 2, d / 2)}), 0.0, top);
    }
    default:
      return Obstacle::cylinder(c, rng.uniform(4, 12), 0.0, top);
  }
}

Town makeTown(int count) {
  Town town;
  town.side = std::sqrt(kAreaPerBuilding * count);
  Rng rng(18);
  std::vector<Obstacle> items;
  for (int k = 0; k < count; ++k)
    items.push_back(building(rng, Vec2(rng.uniform(0, town.side), rng.uniform(0, town.side))));
  town.buildings = Obstacles(std::move(items));
  town.uavs.resize(kUavs, 3);
  town.next.resize(kUavs, 3);
  for (int i = 0; i < kUavs; ++i) {
    Vec3 p;
    do {
      p = Vec3(rng.uniform(0, town.side), rng.uniform(0, town.side), rng.uniform(5, 60));
    } while (std::any_of(town.buildings.begin(), town.buildings.end(),
                         [&](const Obstacle& o) { return o.distance(p) < 0.1; }));
    const double heading = rng.uniform(0.0, 2.0 * std::numbers::pi);
    town.uavs.row(i) = p.transpose();
    town.next.row(i) = (p + 0.5 * Vec3(std::cos(heading), std::sin(heading), 0.0)).transpose();
  }
  return town;
}

void BM_FieldFromBuildings(benchmark::State& state) {
  const Town town = makeTown(static_cast<int>(state.range(0)));
  planning::FieldParams params;
  for (auto _ : state) {
    double sum = 0.0;
    for (Index i = 0; i < kUavs; ++i) {
      const Vec3 x = town.uavs.row(i).transpose();
      planning::FieldAccumulator field(params, x, town.next.row(i).transpose());
      town.buildings.forEachNear(x, params.d0Obstacle, [&](const Obstacle& o) { field.addObstacle(o); });
      sum += field.field().sumBObstacle;
    }
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(state.iterations() * kUavs);  // items/s = UAV queries per second
}

void BM_SafetyStep(benchmark::State& state) {
  const Town town = makeTown(static_cast<int>(state.range(0)));
  const Points jammers(0, 3);
  planning::SafetySettings settings;
  planning::SafetyScratch scratch;
  Points next;
  for (auto _ : state) {
    next = town.next;
    benchmark::DoNotOptimize(planning::applySafety(town.uavs, next, town.buildings, jammers, settings, scratch));
  }
  state.SetItemsProcessed(state.iterations() * kUavs);
}

void BM_InsideCount(benchmark::State& state) {
  const Town town = makeTown(static_cast<int>(state.range(0)));
  const Points jammers(0, 3);
  CellList scratch;
  for (auto _ : state) benchmark::DoNotOptimize(countCollisions(town.next, town.buildings, jammers, 0.5, scratch));
  state.SetItemsProcessed(state.iterations() * kUavs);
}

}  // namespace

BENCHMARK(BM_FieldFromBuildings)->Arg(10)->Arg(100)->Arg(10000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SafetyStep)->Arg(10)->Arg(100)->Arg(10000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_InsideCount)->Arg(10)->Arg(100)->Arg(10000)->Unit(benchmark::kMicrosecond);
BENCHMARK_MAIN();
