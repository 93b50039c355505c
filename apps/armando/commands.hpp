// Subcommands of the armando program; each lives in its own cmd_<name>.cpp and receives
// argv with argv[0] = the subcommand name. Return value: exit code (0 ok, 1 run failed,
// 2 bad input).
#pragma once

namespace armando::app {
int cmd_run(int argc, char** argv);
int cmd_check(int argc, char** argv);
int cmd_plugins(int argc, char** argv);
int cmd_describe(int argc, char** argv);
int cmd_eos(int argc, char** argv);
int cmd_spray(int argc, char** argv);
int cmd_import_legacy(int argc, char** argv);
int cmd_export_legacy(int argc, char** argv);
int cmd_inspect(int argc, char** argv);
int cmd_validate(int argc, char** argv);
int cmd_probe(int argc, char** argv);
int cmd_convert(int argc, char** argv);
}  // namespace armando::app
