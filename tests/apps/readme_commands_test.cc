// The README's commands, as a new user copies them into a shell at the checkout's root: every
// folder they write is under out/, which .gitignore ignores, so `git status` stays clean.
#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "tests/apps/cli_harness.h"

namespace {

// The words of every `apps/uavsim` command in the README's fenced blocks (continued lines
// joined).
std::vector<std::vector<std::string>> readmeCommands() {
  std::istringstream in(uavsim::testing::slurp(std::string(UAVSIM_SOURCE_DIR) + "/README.md"));
  std::vector<std::vector<std::string>> commands;
  bool fenced = false;
  std::string line, pending;
  while (std::getline(in, line)) {
    if (line.rfind("```", 0) == 0) {
      fenced = !fenced;
      continue;
    }
    if (!fenced) continue;
    pending += line;
    if (!pending.empty() && pending.back() == '\\') {
      pending.pop_back();
      continue;
    }
    const std::string command = pending.substr(0, pending.find('#'));  // comments aside
    pending.clear();
    if (command.find("apps/uavsim ") == std::string::npos) continue;
    std::istringstream words(command);
    std::vector<std::string> w;
    for (std::string word; words >> word;) w.push_back(word);
    commands.push_back(w);
  }
  return commands;
}

// Under out/ of the checkout, or outside the checkout altogether (an absolute path).
bool underOut(const std::string& path) {
  return path.rfind("out/", 0) == 0 || (!path.empty() && path[0] == '/');
}

TEST(ReadmeCommands, WriteOnlyUnderTheIgnoredOutFolder) {
  const auto commands = readmeCommands();
  ASSERT_GT(commands.size(), 10u);  // the README's examples were found
  const std::string ignored =
      uavsim::testing::slurp(std::string(UAVSIM_SOURCE_DIR) + "/.gitignore");
  ASSERT_NE(ignored.find("/out/"), std::string::npos);
  for (const auto& w : commands) {
    std::string text;
    for (const std::string& word : w) text += word + " ";
    std::size_t at = 0;
    while (at < w.size() && w[at].find("apps/uavsim") == std::string::npos) ++at;
    ASSERT_LT(at + 1, w.size()) << text;
    const std::string& command = w[at + 1];
    for (std::size_t i = at + 2; i < w.size(); ++i) {
      if (w[i] == "--out" || w[i] == "--save-map") {
        ASSERT_LT(i + 1, w.size()) << text;
        EXPECT_TRUE(underOut(w[i + 1])) << "writes " << w[i + 1] << " outside out/: " << text;
      }
      // merge and compare read batch folders the commands above wrote.
      const bool input = (command == "merge" || command == "compare") && w[i][0] != '-' &&
                         w[i - 1] != "--out" && w[i - 1] != "--bootstrap" && w[i - 1] != "--seed" &&
                         w[i - 1] != "--label";
      if (input) {
        EXPECT_TRUE(underOut(w[i])) << "reads " << w[i] << " outside out/: " << text;
      }
    }
  }
}

}  // namespace
