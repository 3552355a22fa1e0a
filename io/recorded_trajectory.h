#pragma once
// RecordedTrajectory: a run's full trajectory held in memory (the rows and
// events a trajectory file holds, io/hdf5_writer.h), with the signals and
// state layout to write them with. A campaign's kept runs are flown into one
// (sim/campaign/campaign.h) and written under /trajectories of the campaign
// file (io/campaign_file_writer.h).

#include <cstddef>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "io/signal_spec.h"

namespace rlvsim {

struct RecordedTrajectory {
  std::vector<SignalSpec> signals;
  std::vector<double> rows;  ///< row-major, one row per grid or event time (as the recorder: no repeated time)
  std::size_t row_count = 0;
  std::vector<std::string> state_names, state_units;
  struct Event {
    std::string name;
    double time = 0.0;  ///< [s]
    std::vector<double> state;
  };
  std::vector<Event> events;
  nlohmann::json config;  ///< the config as run (dispersion applied)
  std::string integrator, dynamics;  ///< as the trajectory file's attributes ("bdf", "six_dof", ...)
};

}  // namespace rlvsim
