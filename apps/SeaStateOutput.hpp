#pragma once
// What `slosh seastate` and `slosh compare` (of seastate scenes) share: the
// settings from the scene's `seastate:` section and the options, and the
// seastate.h5 / seastate.csv pair (README "Roll in irregular seas").

#include "apps/Commands.hpp"
#include "apps/ResultFiles.hpp"
#include "shipdynamics/SeaState.hpp"

#include <optional>
#include <string>
#include <vector>

namespace slosh::app {

/// The scene's seastate section with --hs, --tp, --gamma, --duration, --seeds
/// and --jobs applied (where a allows them); throws UsageError naming what is missing.
SeaStateSettings seastate_settings(const Args& a, const RollScene& sc);

class TaskSplit;

/// The seeds of the plans (all with the same number of seeds; plan p's seed i
/// is task p * seeds + i) as split says, with a progress line per seed on
/// stderr. Returns every plan's result where this process writes the files;
/// nothing on an MPI worker and for a shard (which has written
/// DIR/COMMAND.shard, scene_texts: the scenes' scene_yaml).
std::optional<std::vector<SeaStateResult>> run_seastate_tasks(TaskSplit& split, const std::vector<SeaStatePlan>& plans,
                                                              const std::vector<std::string>& labels,
                                                              const std::vector<std::string>& scene_texts,
                                                              const std::string& dir);

/// Writes seastate.h5 to h5_path and seastate.csv to csv_path (a ResultSet's temporaries).
void write_seastate_h5(const std::string& h5_path, const RollScene& sc, const SeaStateResult& r);
void write_seastate_csv(const std::string& csv_path, const std::string& name, const SeaStateResult& r);

}  // namespace slosh::app

namespace slosh::app {

/// slosh compare of seastate scenes (the first scene has a seastate
/// section): every scene in the first scene's sea (same spectrum, seeds and
/// record), DIR/LABEL/seastate.h5 and .csv each, and DIR/seastate_compare.csv with
/// the RMS reduction of each against the first.
ExitCode compare_seastates(const Args& a, const std::vector<RollScene>& scenes, const std::vector<std::string>& labels);

}  // namespace slosh::app
