// crush: starting crush's Python tools (tools/crush_tools/) from the executable -- the commands
// sweep, calibrate and extract, and the pictures crush pack draws. No shell anywhere: a child gets
// an argv, so no path or value is ever parsed as shell syntax.
#pragma once
#include <string>
#include <vector>

namespace crush {

// The folder that holds the crush_tools package: $CRUSH_TOOLS_DIR if set; else, installed,
// <prefix>/share/crush/tools next to <prefix>/bin/crush; else the source tree crush was built from.
// "" if none of these holds the package.
std::string tools_dir();

// The Python interpreter: $CRUSH_PYTHON if set; else the python3 on PATH if it imports numpy,
// yaml and matplotlib; else /usr/bin/python3 (Debian's, what ci/setup.sh provisions).
std::string python_interpreter();

// The argv that runs tool `name` (python -m crush_tools.<name> args...).
std::vector<std::string> tool_argv(const std::string& name, const std::vector<std::string>& args);

// Replace this process with the tool (PYTHONPATH gains tools_dir()); returns only on failure,
// with a message on stderr naming the interpreter and the reason.
int exec_tool(const std::string& name, const std::vector<std::string>& args);

// Run the tool as a child and wait: its exit status, or -1 if it could not start (why in `why`).
int run_tool(const std::string& name, const std::vector<std::string>& args, std::string& why);

}  // namespace crush
