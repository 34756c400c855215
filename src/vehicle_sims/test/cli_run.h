// Runs a command-line tool from a test: argv-style (posix_spawn, never a shell), its output
// captured through files. Shared by the CLI tests of every package (test-only, never installed).
#pragma once

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

extern char** environ;

namespace vehicle_sims {
namespace testing {

/** What one run of a tool gave. */
struct CliResult {
  int code = -1;    ///< exit status; -1 when killed by a signal or when it could not start
  int signal = 0;   ///< the signal that killed it, 0 when it exited
  std::string out;  ///< stdout (with stderr when the streams were merged)
  std::string err;  ///< stderr (empty when merged; the reason when it could not start)
};

/** Where a run's output goes. */
enum class CliStreams {
  kSeparate,   ///< stdout -> out, stderr -> err
  kMerged,     ///< stdout and stderr interleaved -> out
  kErrorOnly,  ///< stdout discarded, stderr -> err
};

/** Whole text of a file ("" when it cannot be read). */
inline std::string readCliLog(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

/**
 * Runs argv (argv[0]: the program's path, not searched in PATH) with the environment of the
 * test and waits for it. Output is written to `log_stem`.stdout / `log_stem`.stderr (give each
 * test binary its own stem: test binaries may run in parallel) and read back.
 */
inline CliResult runCli(const std::vector<std::string>& args, const std::string& log_stem,
                        CliStreams streams = CliStreams::kSeparate) {
  CliResult r;
  if (args.empty()) {
    r.err = "runCli: no program given";
    return r;
  }
  std::vector<std::string> words = args;
  std::vector<char*> argv;
  for (auto& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  const std::string out_path = log_stem + ".stdout", err_path = log_stem + ".stderr";
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  const int trunc = O_WRONLY | O_CREAT | O_TRUNC;
  if (streams == CliStreams::kErrorOnly) {
    posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
  } else {
    posix_spawn_file_actions_addopen(&fa, 1, out_path.c_str(), trunc, 0644);
  }
  if (streams == CliStreams::kMerged) {
    posix_spawn_file_actions_adddup2(&fa, 1, 2);
  } else {
    posix_spawn_file_actions_addopen(&fa, 2, err_path.c_str(), trunc, 0644);
  }
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, argv[0], &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  if (rc != 0) {
    r.err = "runCli: cannot start " + args.front() + ": " + std::strerror(rc);
    return r;
  }
  int st = 0;
  while (waitpid(pid, &st, 0) < 0 && errno == EINTR) {
  }
  if (WIFEXITED(st)) {
    r.code = WEXITSTATUS(st);
  } else if (WIFSIGNALED(st)) {
    r.signal = WTERMSIG(st);
  }
  if (streams != CliStreams::kErrorOnly) r.out = readCliLog(out_path);
  if (streams != CliStreams::kMerged) r.err = readCliLog(err_path);
  return r;
}

}  // namespace testing
}  // namespace vehicle_sims
