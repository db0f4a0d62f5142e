// Starting the stages of a run as child processes, from an argument vector (no shell), so a
// path with a quote or a `$(...)` in it is only ever a path.
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace sinterbed::app {

struct ChildOptions {
    std::filesystem::path workingDir;  ///< empty: this process's
    std::filesystem::path logFile;     ///< empty: inherit stdout and stderr; else both go (truncated) to this file
    /// Variables set in the child's environment over this process's own (NAME, value).
    std::vector<std::pair<std::string, std::string>> environment;
};

/// The outcome of one child: its exit code, or the signal that ended it.
struct ChildResult {
    int exitCode = 0;    ///< valid when signal == 0
    int signal = 0;      ///< the signal that ended the child, 0 if it exited
    int stopSignal = 0;  ///< SIGINT, SIGTERM or SIGHUP this process received (and passed on) while it ran
    bool ok() const { return signal == 0 && exitCode == 0 && stopSignal == 0; }
};

/// Runs ARGV (argv[0] looked up on PATH when it has no slash) and waits for it. SIGINT, SIGTERM and
/// SIGHUP sent to this process while the child runs are passed on to it, so a pack writes its
/// checkpoint and exits; the child is also sent SIGTERM if this process dies (even by SIGKILL), so
/// no stage is left running unseen. Throws std::runtime_error when the program cannot be started
/// (naming it and the reason).
ChildResult runChild(const std::vector<std::string>& argv, const ChildOptions& options = {});

/// "a b 'c d'": an argument vector as a user could paste it into a shell, for messages only.
std::string displayCommand(const std::vector<std::string>& argv);

}  // namespace sinterbed::app
