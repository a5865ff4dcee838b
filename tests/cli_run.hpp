#pragma once
// Runs the hywave command for the end-to-end tests (HYWAVE_EXE, HYWAVE_SOURCE_DIR).
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

namespace hywave_test {

struct Result {
  int code;
  std::string output;  // stdout + stderr
};

// `ENV hywave ARGS` (ENV: "env VAR=value ... " or empty), waited for.
inline Result run_with(const std::string& env, const std::string& args) {
  const std::string cmd = env + std::string(HYWAVE_EXE) + " " + args + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  std::string out;
  std::array<char, 4096> buf{};
  while (fgets(buf.data(), buf.size(), p)) out += buf.data();
  const int status = pclose(p);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

// `hywave ARGS`, waited for.
inline Result run(const std::string& args) { return run_with("", args); }

// `hywave ARGS` started, not waited for (ARGS split at spaces): its pid, or -1.
inline pid_t spawn(const std::string& args) {
  std::vector<std::string> w{HYWAVE_EXE};
  std::string cur;
  for (char ch : args + " ") {
    if (ch != ' ') {
      cur += ch;
    } else if (!cur.empty()) {
      w.push_back(cur);
      cur.clear();
    }
  }
  std::vector<char*> argv;
  for (auto& s : w) argv.push_back(s.data());
  argv.push_back(nullptr);
  const pid_t pid = fork();
  if (pid == 0) {
    execv(argv[0], argv.data());
    _exit(127);
  }
  return pid;
}

inline std::string src(const std::string& rel) { return std::string(HYWAVE_SOURCE_DIR) + "/" + rel; }

inline std::string read_text(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
}

}  // namespace hywave_test
