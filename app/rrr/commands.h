#pragma once
//! The `rrr` subcommands. Each takes the arguments after its name and returns the exit
//! status (see cli::Exit); bad input is thrown as cli::UsageError.

#include <string>
#include <vector>

namespace rrr::cli {

using ArgList = std::vector<std::string>;

int runIk(const ArgList& args);
int runFk(const ArgList& args);
int runVel(const ArgList& args);
int runAcc(const ArgList& args);
int runWorkspace(const ArgList& args);
//! `rrr map`: singularity, dexterity, orientation and working-mode maps (core/analysis).
int runMap(const ArgList& args);
//! `rrr path`: a path file timed, sampled and checked (core/motion).
int runPath(const ArgList& args);

//! `rrr machine` and `rrr jog` (core/drive); they run their own Qt event loop.
int runMachine(const ArgList& args);
int runJog(const ArgList& args);
//! `rrr run`: a path file timed within the motors' limits and run on the machine.
int runRun(const ArgList& args);
//! `rrr camera measure|sheet|calibrate` (core/vision).
int runCamera(const ArgList& args);
//! `rrr calibrate`: the robot's geometry identified from samples (core/kinematics).
int runCalibrate(const ArgList& args);

}  // namespace rrr::cli
