#include "child_process.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace sinterbed::app {

namespace {

volatile sig_atomic_t g_childPid = 0;
volatile sig_atomic_t g_stopSignal = 0;

extern "C" void forwardStopSignal(int sig)
{
    g_stopSignal = sig;
    if (g_childPid > 0) kill(static_cast<pid_t>(g_childPid), sig);
}

constexpr int kStopSignals[3] = {SIGINT, SIGTERM, SIGHUP};

// In the child, between fork and exec: only async-signal-safe calls. A failure is reported to
// the parent through the close-on-exec pipe as an errno and a stage code.
[[noreturn]] void execChild(const std::vector<char*>& args, char* const* envp, const ChildOptions& o, pid_t parent,
                           int errPipe)
{
    auto fail = [errPipe](int stage) {
        const int report[2] = {errno, stage};
        (void)!write(errPipe, report, sizeof report);
        _exit(127);
    };
    for (int sig : kStopSignals) signal(sig, SIG_DFL);
    // The stage dies with this process: a `kill -9` of the caller leaves no orphan pack.
    if (prctl(PR_SET_PDEATHSIG, SIGTERM) != 0) fail(0);
    if (getppid() != parent) _exit(128 + SIGTERM);
    if (!o.workingDir.empty() && chdir(o.workingDir.c_str()) != 0) fail(1);
    if (!o.logFile.empty()) {
        const int fd = open(o.logFile.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
        if (fd < 0 || dup2(fd, STDOUT_FILENO) < 0 || dup2(fd, STDERR_FILENO) < 0) fail(2);
    }
    execvpe(args[0], args.data(), envp);
    fail(3);
    _exit(127); // not reached (fail exits), but the compiler cannot see it through the lambda
}

// The child's environment: this process's, with options' variables set over it. Built before the
// fork, as the child may not allocate.
std::vector<std::string> childEnvironment(const ChildOptions& o)
{
    std::vector<std::string> env;
    for (char** e = environ; *e != nullptr; ++e) {
        const std::string entry(*e);
        const std::string name = entry.substr(0, entry.find('='));
        bool replaced = false;
        for (const auto& [n, v] : o.environment) replaced = replaced || n == name;
        if (!replaced) env.push_back(entry);
    }
    for (const auto& [n, v] : o.environment) env.push_back(n + "=" + v);
    return env;
}

// exec's form of a list of strings: their C strings, then a null pointer.
std::vector<char*> nullTerminated(const std::vector<std::string>& strings)
{
    std::vector<char*> out;
    for (const auto& s : strings) out.push_back(const_cast<char*>(s.c_str()));
    out.push_back(nullptr);
    return out;
}

}  // namespace

std::string displayCommand(const std::vector<std::string>& argv)
{
    std::string out;
    for (const auto& a : argv) {
        if (!out.empty()) out += ' ';
        const bool plain = !a.empty() && a.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                                             "0123456789_-+=./:,@%") == std::string::npos;
        if (plain) {
            out += a;
            continue;
        }
        out += '\'';
        for (char c : a) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
        out += '\'';
    }
    return out;
}

ChildResult runChild(const std::vector<std::string>& argv, const ChildOptions& options)
{
    if (argv.empty() || argv[0].empty()) throw std::invalid_argument("runChild: empty command");
    const std::vector<char*> args = nullTerminated(argv);
    const std::vector<std::string> envStrings = childEnvironment(options);
    const std::vector<char*> envp = nullTerminated(envStrings);

    int errPipe[2];
    if (pipe2(errPipe, O_CLOEXEC) != 0)
        throw std::runtime_error("cannot start " + argv[0] + ": " + std::strerror(errno));
    std::fflush(stdout);  // our own lines before the child's
    std::fflush(stderr);

    // Stop signals are held from before the fork until the child's pid is known, so one that
    // arrives in between is passed on, not lost.
    sigset_t stops, previousMask;
    sigemptyset(&stops);
    for (int sig : kStopSignals) sigaddset(&stops, sig);
    sigprocmask(SIG_BLOCK, &stops, &previousMask);
    struct sigaction forward {}, previous[3];
    forward.sa_handler = forwardStopSignal;
    sigemptyset(&forward.sa_mask);
    for (int k = 0; k < 3; ++k) sigaction(kStopSignals[k], &forward, &previous[k]);
    g_stopSignal = 0;

    const pid_t parent = getpid();
    const pid_t pid = fork();
    if (pid == 0) {
        sigprocmask(SIG_SETMASK, &previousMask, nullptr);
        close(errPipe[0]);
        execChild(args, envp.data(), options, parent, errPipe[1]);
    }
    const int forkErrno = errno;
    close(errPipe[1]);
    g_childPid = pid > 0 ? pid : 0;
    sigprocmask(SIG_SETMASK, &previousMask, nullptr);
    auto restore = [&] {
        g_childPid = 0;
        for (int k = 0; k < 3; ++k) sigaction(kStopSignals[k], &previous[k], nullptr);
        close(errPipe[0]);
    };
    if (pid < 0) {
        restore();
        throw std::runtime_error("cannot start " + argv[0] + ": " + std::strerror(forkErrno));
    }

    int report[2] = {0, 0};
    ssize_t got;
    while ((got = read(errPipe[0], report, sizeof report)) < 0 && errno == EINTR) {
    }
    int status = 0;
    while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    restore();
    if (got == static_cast<ssize_t>(sizeof report)) {
        static const char* what[] = {"cannot tie it to this process", "cannot enter its working folder",
                                     "cannot open its log file", "cannot run it"};
        const std::string where = report[1] == 1   ? " " + options.workingDir.string()
                                  : report[1] == 2 ? " " + options.logFile.string()
                                                   : std::string();
        throw std::runtime_error("cannot start " + argv[0] + ": " + what[report[1] & 3] + where + ": " +
                                 std::strerror(report[0]));
    }
    ChildResult r;
    r.stopSignal = g_stopSignal;
    if (WIFEXITED(status)) r.exitCode = WEXITSTATUS(status);
    else if (WIFSIGNALED(status)) r.signal = WTERMSIG(status);
    return r;
}

}  // namespace sinterbed::app
