#pragma once
// The defaults of the `simulate` commands: the scenes' parameters with data/sim/defaults.json
// applied. Each scene struct's defaults stand where the file has no key; every key the file
// has is applied. A key that is not known, or a value of the wrong type, is a core::InputError
// naming the key and the file. Keys beginning with "_" and keys ending in "_source" are notes
// (strings) and set nothing.
#include <array>
#include <string>

#include "AppContext.h"
#include "sim/scenes/LBoxScene.h"
#include "sim/scenes/SlumpFlowScene.h"

namespace sccmix::app {

/// `simulate jring`'s ring and the rating of its result.
struct JRingDefaults {
  /// The ring's bars, circle, bar height and the heights' offset. `simulate jring` sets its
  /// bar_diameter_m from bar_diameter_mm.
  sccmix::sim::JRing ring;
  /// The bars' diameter in mm, as --bar-diameter-mm takes it and the output gives it.
  double bar_diameter_mm = 18.0;
  /// The limits of SF - SF_J, in mm, between no, minimal and noticeable blocking (ASTM C1621).
  std::array<double, 2> rating_limits_mm{25.0, 50.0};
};

struct SimDefaults {
  /// `simulate slump`, and `simulate jring` with the ring added. Its solver's yield stress is
  /// the default one (neither --tau-y, --spread-mm nor --recipe-tau-y).
  sccmix::sim::SlumpFlowParams slump;
  JRingDefaults jring;
  sccmix::sim::LBoxParams lbox;
};

/// The defaults of the file `path` (the structs' defaults alone if it does not exist).
SimDefaults readSimDefaults(const std::string& path);

/// The defaults of `dataDir`/sim/defaults.json, read once per directory.
const SimDefaults& simDefaultsIn(const std::string& dataDir);

/// The defaults of the context's data directory.
const SimDefaults& loadSimDefaults(const AppContext& ctx);

/// The defaults of the data directory found without the command line ($SCCMIX_DATA_DIR, else
/// the installed or the source data), for the help texts; nullptr if there is none or it
/// cannot be read.
const SimDefaults* simDefaultsForHelp();

}  // namespace sccmix::app
