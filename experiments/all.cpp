// `swarmtrack repro all`: every reproduction target of SPEC §7, then the
// generated report docs/results.md (never hand-edited). Each target runs as
// its own process of this binary, so the targets stay independent.
#include "common.hpp"
#include "process.hpp"
#include "registry.hpp"

#include "swarmtrack/io/output.hpp"

#include <unistd.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <regex>
#include <sstream>

namespace swarmtrack::experiments {

namespace {

struct Target {
  const char* id;          // repro subcommand
  const char* reportFile;  // Markdown fragment the target writes in its output directory
  bool sweeps;             // takes --runs, --threads and --quick (the engine-based targets)
};

// SPEC §7 order: T3, F5, F13, F6-9, F3, F4, F10-11/T4, H.
constexpr std::array<Target, 7> kTargets = {{{"table3", "table3.md", false},
                                             {"fig5", "report.md", true},
                                             {"fig13", "fig13_metrics.md", false},
                                             {"fig6-9", "note.md", false},
                                             {"fig3", "report.md", true},
                                             {"fig4", "report.md", true},
                                             {"fig10-11", "report.md", true}}};

// Fragments written with a top-level "# " title are demoted one level, so
// every target is a section of the report.
std::string demoteHeadings(const std::string& text) {
  if (text.rfind("# ", 0) != 0) return text;
  return std::regex_replace(text, std::regex("(^|\n)#"), "$1##");
}

// A command's stdout without its trailing newlines and spaces.
std::string commandOutput(const std::string& command) {
  std::string text = runCommand(command).output;
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
  return text;
}

std::string selfPath() {
  std::array<char, 4096> buffer{};
  const ssize_t length = ::readlink("/proc/self/exe", buffer.data(), buffer.size() - 1);
  if (length <= 0) throw std::runtime_error("cannot find the swarmtrack binary (/proc/self/exe)");
  return std::string(buffer.data(), static_cast<std::size_t>(length));
}

int run(const CommonOptions& options, const std::string& reportPath) {
  const std::filesystem::path out(options.out);
  const std::filesystem::path report(reportPath);
  const std::filesystem::path figures = report.parent_path() / "results";
  const std::string self = selfPath();
  const auto start = std::chrono::steady_clock::now();
  std::string body;
  std::string timing = "| target | wall time (s) |\n|---|---|\n";
  for (const auto& target : kTargets) {
    const std::filesystem::path directory = out / target.id;
    std::string command = "'" + self + "' repro " + target.id + " --out '" + directory.string() + "' --seed " +
                          std::to_string(options.seed);
    if (target.sweeps) {
      command += " --threads " + std::to_string(options.threads);
      if (options.runs > 0) command += " --runs " + std::to_string(options.runs);
      if (options.quick) command += " --quick";
    } else if (options.quick && std::string(target.id) == "table3") {
      command += " --runs 50";
    }
    command += " > '" + (directory.string() + ".log") + "'";
    // The report comes from this build: nothing of an earlier invocation is resumed.
    std::filesystem::remove_all(directory);
    std::filesystem::create_directories(directory);
    std::fprintf(stderr, "repro all: %s ...\n", target.id);
    const auto targetStart = std::chrono::steady_clock::now();
    if (runCommand(command).exitCode != 0) {
      throw std::runtime_error(std::string("repro all: target ") + target.id + " failed; see " + directory.string() +
                               ".log");
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - targetStart).count();
    timing += std::string("| ") + target.id + " | " + formatNumber(seconds, 1) + " |\n";
    std::ifstream in(directory / target.reportFile);
    std::stringstream fragment;
    fragment << in.rdbuf();
    // Figures go next to the report, links rewritten to point there.
    const std::filesystem::path targetFigures = figures / target.id;
    std::filesystem::create_directories(targetFigures);
    for (const auto& entry : std::filesystem::directory_iterator(directory)) {
      if (entry.path().extension() == ".png") {
        std::filesystem::copy_file(entry.path(), targetFigures / entry.path().filename(),
                                   std::filesystem::copy_options::overwrite_existing);
      }
    }
    const std::string relative = "results/" + std::string(target.id) + "/";
    body += std::regex_replace(demoteHeadings(fragment.str()), std::regex(R"(\]\(([^/)]+\.png)\))"),
                               "](" + relative + "$1)") +
            "\n";
  }
  const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const std::string commit =
      commandOutput("git -C '" + std::string(SWARMTRACK_SOURCE_DIR) + "' rev-parse --short HEAD 2>/dev/null");
  const std::string dirty =
      commandOutput("git -C '" + std::string(SWARMTRACK_SOURCE_DIR) +
                    "' status --porcelain --untracked-files=no -- . ':!docs/results.md' ':!docs/results' 2>/dev/null");
  std::string header =
      "# swarmtrack: reproduction report\n\n"
      "Generated by `swarmtrack repro all` — do not edit by hand. Commit " +
      (commit.empty() ? std::string("unknown") : commit) + (dirty.empty() ? "" : " (with local changes)") +
      ", first seed " + std::to_string(options.seed) +
      (options.runs > 0 ? ", " + std::to_string(options.runs) + " seeds per setting" : ", default seeds per target") +
      (options.quick ? ", QUICK mode (small runs, not the reproduction)" : "") + ", " +
      std::to_string(options.threads) + " threads, total wall time " + formatNumber(total, 0) + " s on " +
      commandOutput("nproc") +
      " cores.\n\n"
      "Each section puts the paper's number or figure beside ours and says whether it is "
      "reproduced. Model decisions behind the numbers: docs/model.md.\n\n";
  io::writeFileAtomically(report, header + body + "## Run time per target\n\n" + timing);
  std::cout << "repro all: wrote " << report.string() << " and its figures under " << figures.string() << " ("
            << formatNumber(total, 0) << " s)\n";
  return cli::kExitOk;
}

}  // namespace

void registerReproAll(CLI::App& repro, cli::Invocation& invocation) {
  auto* command = repro.add_subcommand("all", "Every reproduction target, then the report docs/results.md");
  auto options = std::make_shared<CommonOptions>();
  auto reportPath = std::make_shared<std::string>(std::string(SWARMTRACK_SOURCE_DIR) + "/docs/results.md");
  addCommonOptions(*command, *options, "results/repro");
  command->add_option("--report", *reportPath, "where to write the report")->capture_default_str();
  command->callback([&invocation, options, reportPath] {
    invocation.run = [options, reportPath] { return run(*options, *reportPath); };
  });
}

}  // namespace swarmtrack::experiments
