#ifndef RAILVBI_TESTS_APPS_RUN_RAILVBI_H_
#define RAILVBI_TESTS_APPS_RUN_RAILVBI_H_

// The railvbi program run as a user runs it, for the CLI tests.

#include <sys/wait.h>

#include <cstdio>
#include <string>

namespace railvbi::testing_support {

struct Result {
  int exit_code;
  std::string output;  // stdout and stderr together
};

// Runs `command` through the shell and collects its output (stderr joined in).
inline Result RunShell(const std::string& command_line) {
  const std::string command = command_line + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  std::string output;
  char buffer[4096];
  while (size_t n = fread(buffer, 1, sizeof(buffer), pipe)) output.append(buffer, n);
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, output};
}

// Runs `railvbi ARGUMENTS` (the build's binary) through the shell and collects its output.
inline Result RunRailvbi(const std::string& arguments) {
  return RunShell(std::string(RAILVBI_BINARY) + " " + arguments);
}

}  // namespace railvbi::testing_support

#endif  // RAILVBI_TESTS_APPS_RUN_RAILVBI_H_
