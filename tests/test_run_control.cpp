/// Checkpoint schedule (run_control.hpp) and the checkpoint case keys.
#include <gtest/gtest.h>

#include <fstream>

#include "mrmps/case/read_case.hpp"
#include "mrmps/solver/run_control.hpp"

using namespace mrmps;

TEST(CheckpointSchedule, SimulatedInterval) {
  // Every 0.1 s of simulated time, at the first step that reaches it (dt 0.03: steps 4, 7, 10).
  CheckpointSchedule s(0.1, 0, 0);
  s.start(0, 0);
  std::vector<long> at;
  double t = 0;
  for (long step = 1; step <= 10; ++step) {
    t += 0.03;
    if (s.due(t, step, 0)) {
      at.push_back(step);
      s.written(t, 0);
    }
  }
  EXPECT_EQ(at, (std::vector<long>{4, 7, 10}));
}

TEST(CheckpointSchedule, RestartContinuesTheSimulatedSchedule) {
  // Restarted at t = 0.12 (after the checkpoint at 0.1): the next one is due at 0.2, not 0.22.
  CheckpointSchedule s(0.1, 0, 0);
  s.start(0.12, 0);
  EXPECT_FALSE(s.due(0.19, 7, 0));
  EXPECT_TRUE(s.due(0.2, 8, 0));
  // Restarted exactly at a checkpoint time: not due again at once.
  s.start(0.2, 0);
  EXPECT_FALSE(s.due(0.2, 8, 0));
  EXPECT_TRUE(s.due(0.3, 9, 0));
}

TEST(CheckpointSchedule, WallIntervalAndSteps) {
  CheckpointSchedule wall(0, 60, 0);
  wall.start(0, 1000);
  EXPECT_FALSE(wall.due(0.5, 3, 1059));
  EXPECT_TRUE(wall.due(0.5, 3, 1060));
  wall.written(0.5, 1060);
  EXPECT_FALSE(wall.due(0.6, 4, 1100));
  CheckpointSchedule steps(0, 0, 20);
  steps.start(0, 0);
  EXPECT_FALSE(steps.due(1, 19, 0));
  EXPECT_TRUE(steps.due(1, 20, 0));
  CheckpointSchedule off;
  EXPECT_FALSE(off.due(1e9, 20, 1e9));
}

TEST(CheckpointSchedule, WaitsForAnAlignedStep) {
  // Aligned to 10 steps (ppe.preconditioner_lag): due by simulated time at step 34 (0.1 s), it
  // is written at 40; every_steps 25 are written at the steps asked for.
  CheckpointSchedule s(0.1, 0, 25, 10);
  s.start(0, 0);
  std::vector<long> at;
  for (long step = 1; step <= 50; ++step) {
    const double t = 0.003 * step;  // 0.1 s reached at step 34
    if (s.due(t, step, 0)) {
      at.push_back(step);
      s.written(t, 0);
    }
  }
  EXPECT_EQ(at, (std::vector<long>{25, 40, 50}));
}

TEST(CheckpointKeys, DefaultsOffAndNegativeRejected) {
  const std::string file = "/tmp/mrmps_test_checkpoint_keys.yaml";
  std::ofstream(file) << "particles: {spacing: 0.01}\n"
                         "geometry:\n  tank: {min: [0, 0], max: [0.4, 0.4]}\n"
                         "  fluid:\n    - {min: [0, 0], max: [0.2, 0.3]}\n"
                         "time: {end: 0.5}\n";
  const CaseParams p = read_case(file, {});
  EXPECT_EQ(p.checkpoint.interval, 0);
  EXPECT_EQ(p.checkpoint.wall_interval, 0);
  EXPECT_EQ(p.checkpoint.every_steps, 0);
  EXPECT_TRUE(p.restart.empty());
  const CaseParams q = read_case(file, {"checkpoint.wall_interval=1800", "restart=runs/x/checkpoints/000100.h5"});
  EXPECT_EQ(q.checkpoint.wall_interval, 1800);
  EXPECT_EQ(q.restart, "runs/x/checkpoints/000100.h5");
  for (const char* bad : {"checkpoint.interval=-1", "checkpoint.wall_interval=-5", "checkpoint.every_steps=-2"}) {
    try {
      read_case(file, {bad});
      FAIL() << "no error for " << bad;
    } catch (const CaseError& e) {
      const std::string key = std::string(bad).substr(0, std::string(bad).find('='));
      EXPECT_NE(std::string(e.what()).find("key '" + key + "'"), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW(read_case(file, {"checkpoint.intervall=1"}), CaseError);  // unknown key
}
