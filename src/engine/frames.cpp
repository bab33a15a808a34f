#include "swarmtrack/engine/frames.hpp"

#include "swarmtrack/core/check.hpp"
#include "swarmtrack/io/output.hpp"
#include "swarmtrack/io/snapshot.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

namespace swarmtrack {

namespace {

constexpr std::uint32_t kFormatVersion = 1;
constexpr std::uint32_t kNoReceiver16 = 0xFFFF;
constexpr std::uint32_t kNoReceiver32 = 0xFFFFFFFF;

void copyPoints(const Points& points, std::vector<float>& out) {
  out.resize(static_cast<std::size_t>(points.rows()) * 3);
  for (Eigen::Index i = 0; i < points.rows(); ++i) {
    for (Eigen::Index d = 0; d < 3; ++d) out[static_cast<std::size_t>(i * 3 + d)] = static_cast<float>(points(i, d));
  }
}

// The median of `values`, which it reorders.
double median(std::vector<double>& values) {
  if (values.empty()) return 0.0;
  const auto middle = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), middle, values.end());
  return *middle;
}

// Little-endian bytes appended to a string (every supported target is little-endian).
class ByteWriter {
 public:
  template <typename T>
  void put(T value) {
    char bytes[sizeof(T)];
    std::memcpy(bytes, &value, sizeof(T));
    out_.append(bytes, sizeof(T));
  }
  void padTo4() {
    while (out_.size() % 4 != 0) out_.push_back('\0');
  }
  std::string take() { return std::move(out_); }

 private:
  std::string out_;
};

// The range every frame's values are quantised into (docs/viewer.md).
struct Ranges {
  float lower[3] = {0, 0, 0};
  float upper[3] = {1, 1, 1};
  float powerMax = 0.0F;
  float energyMax = 0.0F;
  float sinrLow = 0.0F;
  float sinrHigh = 1.0F;
};

Ranges rangesOf(const std::vector<const FrameRecorder::Frame*>& frames) {
  Ranges r;
  const float inf = std::numeric_limits<float>::infinity();
  float lower[3] = {inf, inf, inf};
  float upper[3] = {-inf, -inf, -inf};
  float sinrLow = inf;
  float sinrHigh = -inf;
  for (const auto* f : frames) {
    for (std::size_t k = 0; k < f->uavs.size(); ++k) {
      lower[k % 3] = std::min(lower[k % 3], f->uavs[k]);
      upper[k % 3] = std::max(upper[k % 3], f->uavs[k]);
    }
    for (float p : f->power) r.powerMax = std::max(r.powerMax, p);
    for (float e : f->energy) r.energyMax = std::max(r.energyMax, e);
    for (float s : f->sinrDb) {
      if (std::isfinite(s)) {
        sinrLow = std::min(sinrLow, s);
        sinrHigh = std::max(sinrHigh, s);
      }
    }
  }
  for (int d = 0; d < 3; ++d) {
    r.lower[d] = std::isfinite(lower[d]) ? lower[d] : 0.0F;
    r.upper[d] = std::isfinite(upper[d]) ? std::max(upper[d], r.lower[d] + 1e-3F) : 1.0F;
  }
  // A few outliers should not squash the colour scale: clamp to [-30, 60] dB.
  r.sinrLow = std::isfinite(sinrLow) ? std::max(sinrLow, -30.0F) : 0.0F;
  r.sinrHigh = std::isfinite(sinrHigh) ? std::max(std::min(sinrHigh, 60.0F), r.sinrLow + 1e-3F) : 1.0F;
  return r;
}

std::uint8_t byteOf(float value, float low, float high) {
  if (!(high > low)) return 0;
  const float t = std::clamp((value - low) / (high - low), 0.0F, 1.0F);
  return static_cast<std::uint8_t>(std::lround(t * 255.0F));
}

void encodeFrame(const FrameRecorder::Frame& f, const Ranges& r, bool wideIndex, bool wideTarget, ByteWriter& w) {
  w.put(static_cast<std::uint32_t>(f.step));
  w.put(static_cast<float>(f.kRep));
  w.put(static_cast<float>(f.medianInterference));
  for (float v : f.targets) w.put(v);
  for (float v : f.jammers) w.put(v);
  for (std::size_t k = 0; k < f.uavs.size(); ++k) {
    const int d = static_cast<int>(k % 3);
    const float t = std::clamp((f.uavs[k] - r.lower[d]) / (r.upper[d] - r.lower[d]), 0.0F, 1.0F);
    w.put(static_cast<std::uint16_t>(std::lround(t * 65535.0F)));
  }
  w.padTo4();
  for (std::int32_t j : f.receiver) {
    if (wideIndex) {
      w.put(j < 0 ? kNoReceiver32 : static_cast<std::uint32_t>(j));
    } else {
      w.put(static_cast<std::uint16_t>(j < 0 ? kNoReceiver16 : static_cast<std::uint32_t>(j)));
    }
  }
  for (std::int32_t t : f.target) {
    if (wideTarget) {
      w.put(static_cast<std::uint16_t>(t));
    } else {
      w.put(static_cast<std::uint8_t>(t));
    }
  }
  // SINR byte 0: silent or no receiver; 1..255: dB in [sinrLow, sinrHigh].
  for (float s : f.sinrDb)
    w.put(std::isfinite(s) ? static_cast<std::uint8_t>(1 + byteOf(s, r.sinrLow, r.sinrHigh) * 254 / 255)
                           : std::uint8_t{0});
  for (float p : f.power) w.put(byteOf(p, 0.0F, r.powerMax));
  for (float e : f.energy) w.put(byteOf(e, 0.0F, r.energyMax));
  w.padTo4();
}

}  // namespace

FrameRecorder::FrameRecorder(int every) : every_(std::max(every, 1)) {}

void FrameRecorder::record(const StepView& view) {
  Frame& f = last_;  // filled in place: a step that is not kept reuses its buffers
  f.step = view.step;
  f.kRep = view.kRep;
  copyPoints(*view.uavs, f.uavs);
  copyPoints(*view.targets, f.targets);
  copyPoints(*view.jammers, f.jammers);
  const std::size_t n = view.receiver->size();
  f.receiver.assign(view.receiver->begin(), view.receiver->end());
  f.target.assign(view.targetOfUav->begin(), view.targetOfUav->end());
  f.sinrDb.resize(n);
  f.power.resize(n);
  f.energy.resize(n);
  interference_.clear();
  for (std::size_t i = 0; i < n; ++i) {
    const bool live = (*view.receiver)[i] != kNoIndex && (*view.power)[i] > 0.0 && (*view.sinr)[i] > 0.0;
    f.sinrDb[i] =
        live ? static_cast<float>(10.0 * std::log10((*view.sinr)[i])) : std::numeric_limits<float>::quiet_NaN();
    f.power[i] = static_cast<float>((*view.power)[i]);
    f.energy[i] = static_cast<float>((*view.energy)[i]);
    if ((*view.receiver)[i] != kNoIndex) interference_.push_back((*view.interference)[i]);
  }
  f.medianInterference = median(interference_);
  lastPending_ = view.step % every_ != 0;
  if (!lastPending_) kept_.push_back(f);
}

std::vector<const FrameRecorder::Frame*> FrameRecorder::frames() const {
  std::vector<const Frame*> all;
  for (const auto& f : kept_) all.push_back(&f);
  if (lastPending_) all.push_back(&last_);
  return all;
}

std::size_t FrameRecorder::frameCount() const { return kept_.size() + (lastPending_ ? 1 : 0); }

std::string FrameRecorder::encode() const {
  const std::vector<const Frame*> all = frames();
  SWARMTRACK_CHECK(!all.empty(), "a run reports at least its start");
  const Ranges r = rangesOf(all);
  const std::size_t uavs = all.front()->receiver.size();
  const bool wideIndex = uavs >= kNoReceiver16;
  const bool wideTarget = all.front()->targets.size() / 3 > 255;
  ByteWriter w;
  for (char c : std::string("STVF")) w.put(c);
  w.put(kFormatVersion);
  w.put(static_cast<std::uint32_t>(uavs));
  w.put(static_cast<std::uint32_t>(all.front()->targets.size() / 3));
  w.put(static_cast<std::uint32_t>(all.front()->jammers.size() / 3));
  w.put(static_cast<std::uint32_t>(all.size()));
  w.put(static_cast<std::uint32_t>(wideIndex ? 4 : 2));
  w.put(static_cast<std::uint32_t>(wideTarget ? 2 : 1));
  for (float v : r.lower) w.put(v);
  for (float v : r.upper) w.put(v);
  w.put(r.powerMax);
  w.put(r.energyMax);
  w.put(r.sinrLow);
  w.put(r.sinrHigh);
  for (const auto* f : all) encodeFrame(*f, r, wideIndex, wideTarget, w);
  return w.take();
}

nlohmann::json FrameRecorder::metadata(const Scenario& scenario, const RunSummary& summary) const {
  const config::ChannelConfig& ch = scenario.config.channel;
  return {{"format", "swarmtrack-frames"},
          {"version", kFormatVersion},
          {"scenario", summary.scenario},
          {"seed", summary.seed},
          {"steps", summary.steps},
          {"completion_step", summary.completionStep},
          {"frame_every", every_},
          {"frames", frameCount()},
          {"step_duration_s", scenario.stepDuration()},
          {"algorithms", scenario.config.association.clusterer + " + " + scenario.config.planning.planner + " + " +
                             scenario.config.power.policy},
          {"channel",
           {{"alpha", ch.path_loss_exponent},
            {"d_ref", ch.d_ref},
            {"omega", ch.nakagami_omega},
            {"jammer_power_w", ch.jammer_power},
            {"p_max_w", ch.p_max},
            {"sinr_threshold_db", ch.sinr_threshold_db}}},
          {"obstacles", io::shapesToJson(scenario.obstacles)}};
}

void FrameRecorder::write(const std::filesystem::path& directory, const Scenario& scenario,
                          const RunSummary& summary) const {
  io::writeFileAtomically(directory / "frames.bin", encode());
  io::writeFileAtomically(directory / "frames.json", metadata(scenario, summary).dump(1) + "\n");
}

}  // namespace swarmtrack
