#include "suggest.hpp"

#include <algorithm>

namespace bpm::cli {

std::size_t edit_distance(const std::string& a, const std::string& b) {
  const std::size_t n = a.size(), m = b.size();
  std::vector<std::vector<std::size_t>> d(n + 1, std::vector<std::size_t>(m + 1));
  for (std::size_t i = 0; i <= n; ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= m; ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= n; ++i)
    for (std::size_t j = 1; j <= m; ++j) {
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  return d[n][m];
}

std::optional<std::string> nearest_name(const std::string& typed, const std::vector<std::string>& candidates) {
  std::optional<std::string> best;
  std::size_t best_d = 3;
  for (const std::string& c : candidates) {
    const std::size_t d = edit_distance(typed, c);
    const std::size_t core = c.size() - (c.rfind("--", 0) == 0 ? 2 : 0);
    if (d < best_d && 2 * d < core) best = c, best_d = d;
  }
  return best;
}

namespace {

std::vector<std::string> command_names(const CLI::App& app) {
  std::vector<std::string> names;
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) names.push_back(sub->get_name());
  return names;
}

std::vector<std::string> flag_names(const CLI::App& cmd) {
  std::vector<std::string> names = {"--help", "--version"};
  for (const CLI::Option* opt : cmd.get_options())
    for (const std::string& l : opt->get_lnames()) names.push_back("--" + l);
  return names;
}

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const std::string& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

}  // namespace

std::string unknown_argument(const CLI::App& app, int argc, const char* const* argv) {
  if (argc < 2) return "";
  const std::string first = argv[1];
  if (first.empty() || first[0] == '-') return "";  // --help, --version: CLI11's own
  const std::vector<std::string> commands = command_names(app);
  if (std::find(commands.begin(), commands.end(), first) == commands.end()) {
    const auto near = nearest_name(first, commands);
    return "'" + first + "' is not a bpm2d command" + (near ? "; did you mean '" + *near + "'?" : "") +
           " (commands: " + joined(commands) + "; bpm2d --help lists them)";
  }
  const CLI::App* cmd = app.get_subcommand(first);  // exists: checked above
  const std::vector<std::string> flags = flag_names(*cmd);
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--") break;  // what follows is positional
    if (a.rfind("--", 0) != 0 || a.size() == 2) continue;
    const std::string name = a.substr(0, a.find('='));
    if (std::find(flags.begin(), flags.end(), name) != flags.end()) continue;
    const auto near = nearest_name(name, flags);
    return name + ": is not a flag of 'bpm2d " + first + "'" + (near ? "; did you mean " + *near + "?" : "") +
           " (bpm2d " + first + " --help lists its flags)";
  }
  return "";
}

}  // namespace bpm::cli
