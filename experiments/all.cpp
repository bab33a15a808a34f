#include "all.hpp"

#include "process.hpp"

#include "swarmtrack/io/output.hpp"

#include <unistd.h>
#include <CLI/CLI.hpp>

#include <array>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <regex>
#include <sstream>
#include <stdexcept>

namespace swarmtrack::experiments::all {

namespace {

struct TargetSpec {
  const char* id;          // repro subcommand
  const char* reportFile;  // Markdown fragment the target writes in its output directory
  bool sweeps;             // takes --runs, --threads and --quick (the engine-based targets)
  int quickRuns;           // without --quick of its own: --runs under `all --quick` (0: none)
};

// SPEC §7 order: T3, F5, F13, F6-9, F3, F4, F10-11/T4, H.
constexpr std::array<TargetSpec, 7> kTargets = {{{"table3", "table3.md", false, 50},
                                                 {"fig5", "report.md", true, 0},
                                                 {"fig13", "fig13_metrics.md", false, 0},
                                                 {"fig6-9", "note.md", false, 0},
                                                 {"fig3", "report.md", true, 0},
                                                 {"fig4", "report.md", true, 0},
                                                 {"fig10-11", "report.md", true, 0}}};
// --with-study: the designed experiment of docs/study.md, after the reproduction.
constexpr TargetSpec kStudy{"study", "report.md", true, 0};

std::string selfPath() {
  std::array<char, 4096> buffer{};
  const ssize_t length = ::readlink("/proc/self/exe", buffer.data(), buffer.size() - 1);
  if (length <= 0) throw std::runtime_error("cannot find the swarmtrack binary (/proc/self/exe)");
  return std::string(buffer.data(), static_cast<std::size_t>(length));
}

// A command's stdout without its trailing newlines and spaces ("" when it fails to start).
std::string outputOf(const std::string& command) {
  std::string text = runCommand(command).output;
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
  return text;
}

std::string commandLine(const std::string& self, const TargetSpec& target, const CommonOptions& options,
                        const std::filesystem::path& directory) {
  std::string command = shellQuote(self) + " repro " + target.id + " --out " + shellQuote(directory.string()) +
                        " --seed " + std::to_string(options.seed);
  if (target.sweeps) {
    command += " --threads " + std::to_string(options.threads);
    if (options.runs > 0) command += " --runs " + std::to_string(options.runs);
    if (options.quick) command += " --quick";
  } else if (options.quick && target.quickRuns > 0) {
    command += " --runs " + std::to_string(target.quickRuns);
  }
  return command + " > " + shellQuote(directory.string() + ".log");
}

Section runTarget(const std::string& self, const TargetSpec& target, const CommonOptions& options) {
  const std::filesystem::path directory = std::filesystem::path(options.out) / target.id;
  // The report comes from this build: nothing of an earlier invocation is resumed.
  std::filesystem::remove_all(directory);
  std::filesystem::create_directories(directory);
  std::fprintf(stderr, "repro all: %s ...\n", target.id);
  const auto start = std::chrono::steady_clock::now();
  if (runCommand(commandLine(self, target, options, directory)).exitCode != 0) {
    throw std::runtime_error(std::string("repro all: target ") + target.id + " failed; see " + directory.string() +
                             ".log");
  }
  Section section;
  section.target = target.id;
  section.fragmentFile = (directory / target.reportFile).string();
  section.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::ifstream in(directory / target.reportFile);
  section.found = in.good();
  std::stringstream fragment;
  fragment << in.rdbuf();
  section.fragment = fragment.str();
  for (const auto& entry : std::filesystem::directory_iterator(directory)) {
    if (entry.path().extension() == ".png") section.figures.push_back(entry.path());
  }
  return section;
}

// Fragments written with a top-level "# " title are demoted one level, so
// every target is a section of the report.
std::string demoteHeadings(const std::string& text) {
  if (text.rfind("# ", 0) != 0) return text;
  return std::regex_replace(text, std::regex("(^|\n)#"), "$1##");
}

}  // namespace

Result compute(const Options& options) {
  Result result;
  result.options = options;
  const std::string self = selfPath();
  const auto start = std::chrono::steady_clock::now();
  for (const auto& target : kTargets) result.sections.push_back(runTarget(self, target, options.common));
  if (options.withStudy) result.sections.push_back(runTarget(self, kStudy, options.common));
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const std::string git = "git -C " + shellQuote(SWARMTRACK_SOURCE_DIR);
  result.commit = outputOf(git + " rev-parse --short HEAD 2>/dev/null");
  result.localChanges = !outputOf(git +
                                  " status --porcelain --untracked-files=no -- . ':!docs/results.md' "
                                  "':!docs/results' 2>/dev/null")
                             .empty();
  result.cores = outputOf("nproc");
  return result;
}

Checks judge(const Result& result) {
  Checks checks;
  for (const Section& s : result.sections) {
    checks.push_back(
        {s.target + " wrote its report fragment", s.found && !s.fragment.empty() ? "yes" : "no", s.fragmentFile});
  }
  return checks;
}

std::string markdown(const Result& result) {
  const CommonOptions& o = result.options.common;
  std::string body;
  report::Table timing({"target", "wall time (s)"});
  for (const Section& s : result.sections) {
    const std::string relative = "results/" + s.target + "/";
    body +=
        std::regex_replace(demoteHeadings(s.fragment), std::regex(R"(\]\(([^/)]+\.png)\))"), "](" + relative + "$1)") +
        "\n";
    timing.row({s.target, formatNumber(s.seconds, 1)});
  }
  return "# swarmtrack: reproduction report\n\nGenerated by `swarmtrack repro all` — do not edit by hand. Commit " +
         (result.commit.empty() ? std::string("unknown") : result.commit) +
         (result.localChanges ? " (with local changes)" : "") + ", first seed " + std::to_string(o.seed) +
         (o.runs > 0 ? ", " + std::to_string(o.runs) + " seeds per setting" : ", default seeds per target") +
         (o.quick ? ", QUICK mode (small runs, not the reproduction)" : "") + ", " + std::to_string(o.threads) +
         " threads, total wall time " + formatNumber(result.seconds, 0) + " s on " + result.cores +
         " cores.\n\nEach section puts the paper's number or figure beside ours and says whether it is reproduced. "
         "Model decisions behind the numbers: docs/model.md.\n\n" +
         body + "## Run time per target\n\n" + timing.text();
}

void write(const Result& result, const std::filesystem::path& report) {
  // Figures go next to the report; markdown() points the links there.
  for (const Section& s : result.sections) {
    const std::filesystem::path figures = report.parent_path() / "results" / s.target;
    std::filesystem::create_directories(figures);
    for (const auto& png : s.figures) {
      std::filesystem::copy_file(png, figures / png.filename(), std::filesystem::copy_options::overwrite_existing);
    }
  }
  // `repro scale --report` writes its section into the report; a rewrite keeps it.
  std::string text = markdown(result);
  if (std::filesystem::exists(report)) {
    std::ifstream in(report);
    std::stringstream old;
    old << in.rdbuf();
    const std::string scale = report::markedSection(old.str(), "scale");
    if (!scale.empty()) text = report::replaceMarkedSection(text, "scale", scale, "## Run time per target");
  }
  io::writeFileAtomically(report, text);
}

namespace {

void run(const Options& options) {
  const Result result = compute(options);
  for (const Check& check : judge(result)) {
    if (check.verdict != "yes") throw std::runtime_error("repro all: no report fragment " + check.evidence);
  }
  const std::filesystem::path report(options.report);
  write(result, report);
  std::cout << "repro all: wrote " << report.string() << " and its figures under "
            << (report.parent_path() / "results").string() << " (" << formatNumber(result.seconds, 0) << " s)\n";
}

}  // namespace

Target target() {
  return {"all", "Every reproduction target, then the report docs/results.md", [](CLI::App& command) {
            auto options = std::make_shared<Options>();
            addCommonOptions(command, options->common, "results/repro");
            command.add_option("--report", options->report, "where to write the report")->capture_default_str();
            command.add_flag("--with-study", options->withStudy,
                             "also run `repro study` (where each claim holds) and add its section");
            return Run([options] { run(*options); });
          }};
}

}  // namespace swarmtrack::experiments::all
