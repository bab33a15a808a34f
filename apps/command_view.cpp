// `swarmtrack view RUN_DIR [--out FILE] [--compare OTHER]`: one self-contained
// HTML replay of a run recorded with `run --frames` (docs/viewer.md).
#include "commands.hpp"

#include "swarmtrack/io/output.hpp"

#include <nlohmann/json.hpp>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

namespace swarmtrack::cli {

namespace {

namespace fs = std::filesystem;

// The viewer bundle (viewer/, built by CMake) lies next to the executable.
constexpr const char* kBundleName = "swarmtrack-viewer.js";

std::string readFile(const fs::path& path, const std::string& flag) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw config::ConfigError(flag + " = " + path.string() + ": cannot read");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

fs::path bundlePath() {
  std::error_code error;
  const fs::path self = fs::read_symlink("/proc/self/exe", error);
  const fs::path path = (error ? fs::current_path() : self.parent_path()) / kBundleName;
  if (!fs::exists(path)) {
    throw config::ConfigError("view: " + path.string() +
                              ": viewer bundle missing (this swarmtrack was built with SWARMTRACK_BUILD_VIEWER=OFF)");
  }
  return path;
}

std::string base64(const std::string& bytes) {
  static constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    std::uint32_t v = static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[i])) << 16;
    if (i + 1 < bytes.size()) v |= static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[i + 1])) << 8;
    if (i + 2 < bytes.size()) v |= static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[i + 2]));
    out.push_back(kAlphabet[(v >> 18) & 63]);
    out.push_back(kAlphabet[(v >> 12) & 63]);
    out.push_back(i + 1 < bytes.size() ? kAlphabet[(v >> 6) & 63] : '=');
    out.push_back(i + 2 < bytes.size() ? kAlphabet[v & 63] : '=');
  }
  return out;
}

// Text inside <script>: "</" would end the element early.
std::string scriptSafe(std::string text) {
  for (std::size_t at = text.find("</"); at != std::string::npos; at = text.find("</", at + 3))
    text.insert(at + 1, "\\");
  return text;
}

// One run's data as two inline script elements (JSON and base64 frames).
std::string runElements(const fs::path& run, int index, const std::string& flag) {
  if (!fs::exists(run / "frames.bin")) {
    throw config::ConfigError(flag + " = " + run.string() + ": no frames.bin (record the run with `run --frames`)");
  }
  nlohmann::json data;
  data["meta"] = nlohmann::json::parse(readFile(run / "frames.json", flag));
  data["steps_csv"] = readFile(run / "steps.csv", flag);
  data["associations_csv"] = fs::exists(run / "associations.csv") ? readFile(run / "associations.csv", flag) : "";
  data["name"] = run.filename().string().empty() ? run.parent_path().filename().string() : run.filename().string();
  const std::string id = std::to_string(index);
  return "<script type=\"application/json\" id=\"st-run-" + id + "\">" + scriptSafe(data.dump()) + "</script>\n" +
         "<script type=\"application/octet-stream\" id=\"st-frames-" + id + "\">" +
         base64(readFile(run / "frames.bin", flag)) + "</script>\n";
}

int writeView(const std::string& runDir, const std::string& out, const std::string& compare) {
  std::string bundle = readFile(bundlePath(), "view");
  if (bundle.find("</script") != std::string::npos) bundle = scriptSafe(bundle);
  std::string html =
      "<!doctype html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n<title>swarmtrack view</title>\n"
      "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n</head><body>\n";
  html += runElements(runDir, 0, "RUN_DIR");
  if (!compare.empty()) html += runElements(compare, 1, "--compare");
  html += "<script>\n" + bundle + "\n</script>\n</body></html>\n";
  const fs::path target = out.empty() ? fs::path(runDir) / "view.html" : fs::path(out);
  io::writeFileAtomically(target, html);
  std::cout << "swarmtrack view: wrote " << target.string() << " (" << html.size() << " bytes)\n";
  return kExitOk;
}

}  // namespace

void addViewCommand(CLI::App& app, Invocation& invocation) {
  auto* command = app.add_subcommand("view", "Write a self-contained HTML replay of a run recorded with --frames");
  auto run = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  auto compare = std::make_shared<std::string>();
  command->add_option("run_dir", *run, "run folder (from `swarmtrack run ... --frames`)")->required();
  command->add_option("--out", *out, "HTML file to write (default: RUN_DIR/view.html)");
  command->add_option("--compare", *compare, "a second run of the same scenario, played side by side");
  command->callback(
      [&invocation, run, out, compare] { invocation.run = [=] { return writeView(*run, *out, *compare); }; });
}

}  // namespace swarmtrack::cli
