// cdprsim: command-line front end of the cdprsim toolkit.
#include <exception>

#include <CLI/CLI.hpp>
#include <fmt/core.h>

#include "cdpr/io/model_io.hpp"
#include "cdpr/io/report_png.hpp"
#include "cdpr/io/result_folder.hpp"
#include "cdpr/io/safe_text.hpp"
#include "cdpr/version.hpp"
#include "choose_command.hpp"
#include "commands.hpp"
#include "exit_codes.hpp"
#include "sweep_command.hpp"
#include "workspace_command.hpp"

int main(int argc, char** argv) {
  using namespace cdpr::cli;
  CLI::App app{
      "cdprsim: model, simulate and design cable-suspended parallel robots (CPR).\n"
      "Units: SI throughout (m, kg, s, rad, N, N m)."};
  app.set_version_flag("--version", std::string("cdprsim ") + cdpr::kVersion);
  app.require_subcommand(1);
  // CLI11 quotes the arguments it refuses: escape them like every other echo of input
  app.failure_message([](const CLI::App*, const CLI::Error& e) {
    return cdpr::io::escape_text(e.what()) + "\nRun with --help for more information.\n";
  });
  const auto run = register_commands(app);
  const WorkspaceCommand workspace = register_workspace_command(app);
  const ChooseCommand choose = register_choose_command(app);
  const SweepCommand sweep = register_sweep_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kExitOk : kExitUsage;
  }
  try {
    if (choose.command->parsed()) return choose.run();
    if (sweep.command->parsed()) return sweep.run();
    return workspace.command->parsed() ? workspace.run() : run();
  } catch (const cdpr::io::FileError& e) {
    fmt::print(stderr, "{}\n", e.what());  // Diagnostic::str() escaped each line
    return kExitModelError;
  } catch (const cdpr::io::FolderRefused& e) {
    fmt::print(stderr, "cdprsim: {}\n", cdpr::io::escape_text(e.what()));  // holds --out
    return kExitUsage;
  } catch (const cdpr::io::ToolError& e) {
    fmt::print(stderr, "cdprsim: {}\n", cdpr::io::escape_text(e.what()));
    return kExitTool;
  } catch (const std::exception& e) {
    fmt::print(stderr, "cdprsim: internal error: {}\n", cdpr::io::escape_text(e.what()));
    return kExitInternal;
  }
}
