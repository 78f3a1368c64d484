// Runs a shell command for a test and returns what it printed on stdout.
#pragma once

#include <sys/wait.h>

#include <cstdio>
#include <string>

namespace footing::test {

/// stdout of `cmd`; its exit code in *code when given (-1 when it did not exit normally).
inline std::string capture(const std::string& cmd, int* code = nullptr) {
  std::string out;
  FILE* p = ::popen(cmd.c_str(), "r");
  if (!p) return out;
  char buf[4096];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
  const int status = ::pclose(p);
  if (code) *code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return out;
}

}  // namespace footing::test
