// repro scale: the goals of the scale report, its Markdown, files and command line.
#include "process.hpp"
#include "scale.hpp"

#include "swarmtrack/io/output.hpp"

#include <CLI/CLI.hpp>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

namespace swarmtrack::experiments::scale {

namespace {

const Timing* timingAt(const Result& r, int uavs, int threads) {
  for (const Timing& t : r.timings) {
    if (t.uavs == uavs && t.threads == threads) return &t;
  }
  return nullptr;
}

// The faster of 1 and 2 threads at N (the goals are for this 2-core machine).
const Timing* best(const Result& r, int uavs) {
  const Timing* one = timingAt(r, uavs, 1);
  const Timing* two = timingAt(r, uavs, 2);
  if (one == nullptr) return two;
  if (two == nullptr) return one;
  return two->stepSeconds < one->stepSeconds ? two : one;
}

Check stepGoal(const Result& r, int uavs, double goalSeconds, double rssGoal) {
  Check c{"one engine step at N = " + std::to_string(uavs) + " < " + formatSignificant(goalSeconds * 1e3) + " ms" +
              (rssGoal > 0.0 ? ", peak RSS < " + formatSignificant(rssGoal / 1e9) + " GB" : ""),
          "not measured", "size not run"};
  const Timing* t = best(r, uavs);
  if (t == nullptr) return c;
  const bool holds = t->stepSeconds < goalSeconds && (rssGoal <= 0.0 || t->peakRssBytes < rssGoal);
  c.verdict = holds ? "met" : "not met";
  c.evidence = formatSignificant(t->stepSeconds * 1e3) + " ms per step (" + std::to_string(t->threads) +
               " thread(s)), peak RSS " + formatSignificant(t->peakRssBytes / 1e9) + " GB";
  return c;
}

// The fitted exponents (0 from fitExponent: fewer than two sizes in 10^4..10^6).
std::string exponentText(const Result& r) {
  const auto one = [](double e) {
    return e == 0.0 ? std::string("not fitted (fewer than two sizes)") : formatNumber(e, 2);
  };
  return one(r.exponent1) + " (1 thread), " + one(r.exponent2) + " (2 threads)";
}

}  // namespace

Checks judge(const Result& r) {
  Checks checks{stepGoal(r, 10000, 0.010, 0.0), stepGoal(r, 100000, 0.100, 0.0), stepGoal(r, 1000000, 1.5, 4e9)};
  const double exponent = std::max(r.exponent1, r.exponent2);
  checks.push_back({"growth exponent <= 1.15 over 10^4..10^6",
                    exponent == 0.0 ? "not measured" : (exponent <= 1.15 ? "met" : "not met"), exponentText(r)});
  for (const Accuracy& a : r.accuracy) {
    const config::ChannelConfig defaults;
    if (a.theta != defaults.theta || a.nearCells != defaults.near_cells) continue;
    const bool holds = a.relMedian <= 1e-3 && a.relP99 <= 1e-2 && std::abs(a.outageTree - a.outageExact) <= 0.005;
    checks.push_back({"default accuracy at N = " + std::to_string(a.uavs) +
                          ": median rel. error of I^U <= 1e-3, p99 <= 1e-2, outage within 0.005",
                      holds ? "met" : "not met",
                      "median " + formatSignificant(a.relMedian) + ", p99 " + formatSignificant(a.relP99) +
                          ", outage exact " + formatNumber(a.outageExact, 4) + " vs tree " +
                          formatNumber(a.outageTree, 4) + " (no fading)"});
  }
  return checks;
}

namespace {

std::string timingTable(const Result& r) {
  report::Table table({"N", "threads", "ms/step", "channel", "receivers", "prediction (planner)",
                       "prediction (receivers)", "prediction (geometry)", "MFG", "planning (live)", "collisions",
                       "association", "output", "other", "start (s)", "peak RSS (MB)", "estimate (B/UAV)"});
  for (const Timing& t : r.timings) {
    const double per = 1e3 / std::max(1, t.steps);
    const double perSlotStep = 1e3 / std::max(1, t.slotSteps);  // the slot-start phases, amortised
    const PhaseSeconds& p = t.phases;
    table.row({std::to_string(t.uavs), std::to_string(t.threads), formatSignificant(t.stepSeconds * 1e3),
               formatSignificant(p.channel * per), formatSignificant(p.receivers * per),
               formatSignificant(p.predictPlanner * perSlotStep), formatSignificant(p.predictReceivers * perSlotStep),
               formatSignificant(p.predictGeometry * perSlotStep), formatSignificant(p.powerPlan * perSlotStep),
               formatSignificant(p.planning * per), formatSignificant(p.collisions * per),
               formatSignificant(p.association * per), formatSignificant(p.output * per),
               formatSignificant(p.other * per), formatSignificant(p.start), formatSignificant(t.peakRssBytes / 1e6),
               std::to_string(t.estimateBytesPerUav)});
  }
  return table.text();
}

std::string accuracyTable(const Result& r) {
  report::Table table({"N", "theta", "near_cells", "links", "I^U rel. err. median", "p99", "max", "SINR err. dB median",
                       "p99", "max", "outage exact", "outage tree", "outage exact (faded)", "outage tree (faded)",
                       "tree eval (s)"});
  for (const Accuracy& a : r.accuracy) {
    table.row({std::to_string(a.uavs), formatNumber(a.theta, 2), std::to_string(a.nearCells),
               std::to_string(a.receivers), formatSignificant(a.relMedian), formatSignificant(a.relP99),
               formatSignificant(a.relMax), formatSignificant(a.sinrDbMedian), formatSignificant(a.sinrDbP99),
               formatSignificant(a.sinrDbMax), formatNumber(a.outageExact, 4), formatNumber(a.outageTree, 4),
               formatNumber(a.outageExactFaded, 4), formatNumber(a.outageTreeFaded, 4),
               formatSignificant(a.treeSeconds)});
  }
  return table.text();
}

}  // namespace

std::string markdown(const Result& r, const Checks& checks) {
  std::ostringstream md;
  md << "Large swarms at the paper's density (scenarios/large-*.yaml: 20 UAVs per group, one target and jammer per "
        "group, launch square and ring scaled by sqrt(groups / 5)); `channel.interference: auto` sums exactly below "
        "5000 UAVs and with the interference tree above. Each size runs "
     << r.options.steps
     << " steps. The phases that run once per slot (the prediction: planner, receivers, geometry; the MFG solve) "
        "are amortised over the slot's sub-slots, the others over the steps run; step time = their sum (wall "
        "time less the start) per step; phases in ms per step. The machine's 2 cores are shared with other work: times "
        "are noisy. Peak RSS "
        "is the process's, sizes run in increasing order.\n\n";
  report::Table goals({"goal", "verdict", "measured"});
  for (const Check& c : checks) goals.row({c.name, c.verdict, c.evidence});
  md << goals.text() << "\n" << timingTable(r) << "\n";
  md << "Growth exponent of the step time over the sizes run in 10^4..10^6: " << exponentText(r) << ".\n\n";
  md << "Accuracy against the exact sum on the initial deployment (powers uniform in [0, p_max]); every link up to N = "
     << r.options.accuracyLimit << ", " << r.options.accuracySamples
     << " evenly spaced links beyond. Relative error and SINR error without fading; outage also with Nakagami fading "
        "(exact and tree draw different numbers, so those two agree in distribution only).\n\n"
     << accuracyTable(r) << "\n";
  if (r.fullRun) {
    const RunSummary& s = r.full;
    md << "Full run at N = " << r.options.fullRunUavs << " (" << r.fullGroups << " groups): completed "
       << report::yesNo(s.completed) << " at step " << s.completionStep << ", " << s.reassociations
       << " re-associations, mean interference " << formatNumber(s.meanInterferenceDbm, 2) << " dBm, mean SINR "
       << formatNumber(s.meanSinrDb, 2) << " dB, mean outage " << formatNumber(s.meanOutage, 4)
       << ", UAV-UAV collisions " << s.collisionsUavUav << ", wall " << formatSignificant(s.wallSeconds) << " s.\n";
  }
  md << "\n" << report::image("step time vs N", "scale.png") << "\n";
  return md.str();
}

void write(const Result& r, const Checks& checks, const std::filesystem::path& out) {
  std::filesystem::create_directories(out);
  io::CsvTable timings({"uavs", "threads", "steps", "slot_steps", "step_s", "channel_s", "receivers_s",
                        "predict_planner_s", "predict_receivers_s", "predict_geometry_s", "power_s", "planning_s",
                        "collisions_s", "association_s", "output_s", "other_s", "start_s", "peak_rss_bytes"});
  for (const Timing& t : r.timings) {
    const PhaseSeconds& p = t.phases;
    timings.row({static_cast<double>(t.uavs), static_cast<double>(t.threads), static_cast<double>(t.steps),
                 static_cast<double>(t.slotSteps), t.stepSeconds, p.channel, p.receivers, p.predictPlanner,
                 p.predictReceivers, p.predictGeometry, p.powerPlan, p.planning, p.collisions, p.association, p.output,
                 p.other, p.start, t.peakRssBytes});
  }
  timings.write(out / "scale_timings.csv");
  io::CsvTable accuracy({"uavs", "theta", "near_cells", "links", "rel_median", "rel_p99", "rel_max", "sinr_db_median",
                         "sinr_db_p99", "sinr_db_max", "outage_exact", "outage_tree", "outage_exact_faded",
                         "outage_tree_faded"});
  for (const Accuracy& a : r.accuracy) {
    accuracy.row({static_cast<double>(a.uavs), a.theta, static_cast<double>(a.nearCells),
                  static_cast<double>(a.receivers), a.relMedian, a.relP99, a.relMax, a.sinrDbMedian, a.sinrDbP99,
                  a.sinrDbMax, a.outageExact, a.outageTree, a.outageExactFaded, a.outageTreeFaded});
  }
  accuracy.write(out / "scale_accuracy.csv");
  std::ofstream(out / "scale.md") << markdown(r, checks);
  if (!r.options.noPlot) plot("plot_scale.py", {out.string()});
}

std::string reportSection(const Result& r, const Checks& checks) {
  std::string text = markdown(r, checks);
  const std::string plot = report::image("step time vs N", "scale.png");
  const std::size_t at = text.find(plot);
  if (at != std::string::npos)
    text.replace(at, plot.size(), report::image("step time vs N", "results/scale/scale.png"));
  return "## Scale: large swarms (`swarmtrack repro scale`)\n\nGenerated by `swarmtrack repro scale --report` (" +
         std::to_string(r.options.sizes.size()) + " sizes, seed " + std::to_string(r.options.seed) + ").\n\n" + text;
}

void writeReportSection(const Result& r, const Checks& checks, const std::filesystem::path& out,
                        const std::filesystem::path& reportFile) {
  std::string text;
  if (std::filesystem::exists(reportFile)) {
    std::ifstream in(reportFile);
    std::stringstream old;
    old << in.rdbuf();
    text = old.str();
  }
  io::writeFileAtomically(
      reportFile, report::replaceMarkedSection(text, "scale", reportSection(r, checks), "## Run time per target"));
  if (std::filesystem::exists(out / "scale.png")) {
    const std::filesystem::path figures = reportFile.parent_path() / "results" / "scale";
    std::filesystem::create_directories(figures);
    // --out may be the report's own figure folder: then the plot is already there.
    if (!std::filesystem::equivalent(out / "scale.png", figures / "scale.png")) {
      std::filesystem::copy_file(out / "scale.png", figures / "scale.png",
                                 std::filesystem::copy_options::overwrite_existing);
    }
  }
}

namespace {

void run(const Options& options) {
  const Result result = compute(options);
  const Checks checks = judge(result);
  write(result, checks, options.out);
  for (const Check& c : checks) std::cout << c.verdict << ": " << c.name << " (" << c.evidence << ")\n";
  std::cout << "scale: wrote " << options.out << "/scale.md" << std::endl;
  if (!options.report.empty()) {
    writeReportSection(result, checks, options.out, options.report);
    std::cout << "scale: wrote the Scale section of " << options.report << std::endl;
  }
}

}  // namespace

Target target() {
  return {"scale", "Large swarms: step time per phase vs N (1e2..1e6), peak RSS, interference tree accuracy",
          [](CLI::App& command) {
            auto options = std::make_shared<Options>();
            command.add_option("--out", options->out, "output directory")->capture_default_str();
            command.add_option("--scenario", options->scenario, "template scenario (N set per size)")
                ->capture_default_str();
            command.add_option("--sizes", options->sizes, "N values")->capture_default_str();
            command.add_option("--threads", options->threads, "OpenMP thread counts")->capture_default_str();
            command.add_option("--steps", options->steps, "steps per size")
                ->capture_default_str()
                ->check(CLI::PositiveNumber);
            command.add_option("--accuracy-sizes", options->accuracySizes, "N values for the accuracy table")
                ->capture_default_str();
            command.add_option("--accuracy-samples", options->accuracySamples, "links compared beyond 2e4")
                ->capture_default_str();
            command.add_option("--full-run", options->fullRunUavs, "N of the run to completion (0: none)")
                ->capture_default_str();
            command.add_option("--seed", options->seed, "seed")->capture_default_str();
            command.add_flag("--no-plot", options->noPlot, "skip the PNG");
            command.add_option("--report", options->report,
                               "also write the Scale section into this report (e.g. docs/results.md)");
            return Run([options] { run(*options); });
          }};
}

}  // namespace swarmtrack::experiments::scale
