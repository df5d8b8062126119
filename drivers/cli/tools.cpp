#include "cli/tools.hpp"

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>

#ifndef CRUSH_SOURCE_TOOLS_DIR
#define CRUSH_SOURCE_TOOLS_DIR ""
#endif

namespace fs = std::filesystem;

namespace crush {

namespace {

bool has_package(const fs::path& d) {
  std::error_code ec;
  return !d.empty() && fs::is_regular_file(d / "crush_tools" / "__init__.py", ec);
}

std::vector<char*> c_argv(std::vector<std::string>& a) {
  std::vector<char*> v;
  for (auto& s : a) v.push_back(s.data());
  v.push_back(nullptr);
  return v;
}

// Exit status of argv run as a child with stdout and stderr closed (-1: not started).
int quiet_status(std::vector<std::string> argv) {
  const pid_t pid = fork();
  if (pid < 0) return -1;
  if (pid == 0) {
    std::freopen("/dev/null", "w", stdout);
    std::freopen("/dev/null", "w", stderr);
    auto av = c_argv(argv);
    execvp(av[0], av.data());
    _exit(127);
  }
  int st = 0;
  while (waitpid(pid, &st, 0) < 0 && errno == EINTR) {
  }
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

void set_pythonpath() {
  // the tools call back into this executable (crush verify, crush run) unless told another
  if (!std::getenv("CRUSH_EXE")) {
    char self[4096];
    const ssize_t n = readlink("/proc/self/exe", self, sizeof self - 1);
    if (n > 0) self[n] = 0, setenv("CRUSH_EXE", self, 1);
  }
  const std::string d = tools_dir();
  if (d.empty()) return;
  const char* old = std::getenv("PYTHONPATH");
  const std::string v = (old && *old) ? d + ":" + old : d;
  setenv("PYTHONPATH", v.c_str(), 1);
}

}  // namespace

std::string tools_dir() {
  if (const char* e = std::getenv("CRUSH_TOOLS_DIR"); e && *e) return e;
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path installed = self.parent_path().parent_path() / "share" / "crush" / "tools";
    if (has_package(installed)) return installed.string();
  }
  if (has_package(CRUSH_SOURCE_TOOLS_DIR)) return CRUSH_SOURCE_TOOLS_DIR;
  return "";
}

std::string python_interpreter() {
  if (const char* e = std::getenv("CRUSH_PYTHON"); e && *e) return e;
  if (quiet_status({"python3", "-c", "import numpy, yaml, matplotlib"}) == 0) return "python3";
  return "/usr/bin/python3";
}

std::vector<std::string> tool_argv(const std::string& name, const std::vector<std::string>& args) {
  std::vector<std::string> a{python_interpreter(), "-m", "crush_tools." + name};
  a.insert(a.end(), args.begin(), args.end());
  return a;
}

int exec_tool(const std::string& name, const std::vector<std::string>& args) {
  if (tools_dir().empty()) {
    std::fprintf(stderr,
                 "crush %s: the Python tools (crush_tools) are not installed next to this crush "
                 "(<prefix>/share/crush/tools) nor in its source tree; set CRUSH_TOOLS_DIR\n",
                 name.c_str());
    return 2;
  }
  set_pythonpath();
  std::vector<std::string> a = tool_argv(name, args);
  auto av = c_argv(a);
  execvp(av[0], av.data());
  std::fprintf(stderr, "crush %s: cannot start %s: %s (set CRUSH_PYTHON to a python3 with numpy, yaml, matplotlib)\n",
               name.c_str(), a[0].c_str(), std::strerror(errno));
  return 2;
}

int run_tool(const std::string& name, const std::vector<std::string>& args, std::string& why) {
  if (tools_dir().empty()) {
    why = "the Python tools (crush_tools) were not found; set CRUSH_TOOLS_DIR";
    return -1;
  }
  std::vector<std::string> a = tool_argv(name, args);
  std::fflush(nullptr);
  const pid_t pid = fork();
  if (pid < 0) {
    why = std::string("fork: ") + std::strerror(errno);
    return -1;
  }
  if (pid == 0) {
    set_pythonpath();
    auto av = c_argv(a);
    execvp(av[0], av.data());
    std::fprintf(stderr, "crush: cannot start %s: %s\n", a[0].c_str(), std::strerror(errno));
    _exit(127);
  }
  int st = 0;
  while (waitpid(pid, &st, 0) < 0 && errno == EINTR) {
  }
  if (WIFEXITED(st)) {
    if (WEXITSTATUS(st) == 127) why = "could not start " + a[0];
    else if (WEXITSTATUS(st) != 0) why = a[0] + " -m crush_tools." + name + " exited with status " + std::to_string(WEXITSTATUS(st));
    return WEXITSTATUS(st);
  }
  why = "killed by signal " + std::to_string(WTERMSIG(st));
  return -1;
}

}  // namespace crush
