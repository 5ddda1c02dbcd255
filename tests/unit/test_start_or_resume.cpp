// What `mixsph run` decides from what its run directory holds (runtime/start_or_resume.hpp),
// before it writes anything but the lock.
#include "../test_support.hpp"
#include "runtime/start_or_resume.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

using namespace mixsph;
using runtime::StartAction;

namespace fs = std::filesystem;

namespace {

class StartOrResume : public ::testing::Test {
  protected:
    void SetUp() override {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        root_ = fs::temp_directory_path() /
                ("mixsph_start_" + std::to_string(::getpid()) + "_" + info->name());
        fs::remove_all(root_);
        fs::create_directories(root_);
        dir_.root = (root_ / "run").string();
    }
    void TearDown() override { fs::remove_all(root_); }

    void write(const std::string& rel, const std::string& text) const {
        fs::create_directories(fs::path(dir_.path(rel)).parent_path());
        std::ofstream(dir_.path(rel)) << text;
    }
    runtime::RunStart decide(bool fresh = false) {
        said_.str("");
        return runtime::start_or_resume(cc_, dir_, fresh, said_);
    }
    bool said(const std::string& what) const { return said_.str().find(what) != std::string::npos; }

    io::CaseConfig cc_ = test::shipped_config("dam_break.yaml");
    fs::path root_;
    runtime::RunDirectory dir_;
    std::ostringstream said_;
};

TEST_F(StartOrResume, ANewDirectoryStartsANewRun) {
    const auto start = decide();
    EXPECT_EQ(start.action, StartAction::kStartNew);
    // the directory and its lock at once: a second run started beside it is busy
    EXPECT_TRUE(start.lock);
    EXPECT_FALSE(start.point);
    EXPECT_EQ(said_.str(), "");
    EXPECT_TRUE(runtime::holds_only_an_unstarted_run(dir_.root));
    EXPECT_TRUE(fs::exists(dir_.path(".lock")));
}

TEST_F(StartOrResume, ADirectoryAKillLeftWhileItWasBeingMadeStartsANewRun) {
    // what a kill in the first milliseconds left (this version's order, and an older one's)
    for (const bool frames_first : {false, true}) {
        fs::remove_all(dir_.root);
        if (frames_first) fs::create_directories(dir_.path("frames"));
        write(".lock", "");
        write("config.yaml.tmp", "# mixsph reso");
        EXPECT_TRUE(runtime::files_a_run_would_replace(dir_.root).empty());
        const auto start = decide();
        EXPECT_EQ(start.action, StartAction::kStartNew) << said_.str();
        EXPECT_TRUE(start.lock);
    }
    write("frames/frame_000000.h5", "x"); // a frames/ that holds something is the user's
    EXPECT_EQ(runtime::files_a_run_would_replace(dir_.root), std::vector<std::string>{"frames"});
    EXPECT_EQ(decide().refusal, runtime::kBadInput);
}

TEST_F(StartOrResume, ADirectoryThatIsNotARunIsRefusedUntouched) {
    write("config.yaml", "case: dam_break\n"); // the user's own, not a resolved one
    const auto start = decide();
    EXPECT_EQ(start.action, StartAction::kRefuse);
    EXPECT_EQ(start.refusal, runtime::kBadInput);
    EXPECT_TRUE(said("is not a run directory but holds config.yaml")) << said_.str();
    EXPECT_FALSE(fs::exists(dir_.path(".lock"))); // not even the lock was written

    const auto fresh = decide(true); // --fresh moves it aside instead
    EXPECT_EQ(fresh.action, StartAction::kStartNew);
    EXPECT_TRUE(fresh.lock);
}

TEST_F(StartOrResume, ARunStoppedBeforeItsFirstCheckpointStartsOverAtZero) {
    write("config.yaml", cc_.config.canonical_yaml());
    const auto start = decide();
    EXPECT_EQ(start.action, StartAction::kStartOverAtZero);
    EXPECT_TRUE(start.lock);
    ASSERT_FALSE(start.notes.empty());
    EXPECT_EQ(start.notes.back(),
              "no checkpoint was written before the run stopped: starting again from t = 0");
}

TEST_F(StartOrResume, ARunWhoseCheckpointsAreGoneIsRefused) {
    write("config.yaml", cc_.config.canonical_yaml());
    write("status.json", R"({"last_checkpoint": "checkpoints/checkpoint_000000000100.h5"})");
    const auto start = decide();
    EXPECT_EQ(start.action, StartAction::kRefuse);
    EXPECT_EQ(start.refusal, runtime::kBadInput);
    EXPECT_FALSE(start.lock); // released with the refusal
    EXPECT_TRUE(said("its checkpoints are gone")) << said_.str();
}

TEST_F(StartOrResume, AConfigThatChangedWhereARestartCannotIsRefused) {
    write("config.yaml", cc_.config.canonical_yaml());
    write("checkpoints/checkpoint_000000000000.h5", "the state at t = 0");
    write("checkpoints/checkpoint_000000000100.h5", "a checkpoint to resume from");
    cc_ = test::shipped_config("dam_break.yaml", {"tank.length=0.5"});
    const auto start = decide();
    EXPECT_EQ(start.action, StartAction::kRefuse);
    EXPECT_EQ(start.refusal, runtime::kBadInput);
    EXPECT_TRUE(said("in keys that cannot change on restart")) << said_.str();
    EXPECT_TRUE(said("tank.length")) << said_.str();
}

TEST_F(StartOrResume, AChangedConfigBeforeTheFirstCheckpointStartsOverWithIt) {
    // a start that ran out of memory building the case left config.yaml and nothing to
    // resume: the corrected config is taken, and the log says what changed
    write("config.yaml", cc_.config.canonical_yaml());
    cc_ = test::shipped_config("dam_break.yaml", {"tank.length=0.5"});
    const auto start = decide();
    EXPECT_EQ(start.action, StartAction::kStartOverAtZero) << said_.str();
    EXPECT_TRUE(start.lock);
    const auto noted = [&](const std::string& what) {
        for (const auto& n : start.notes)
            if (n.find(what) != std::string::npos) return true;
        return false;
    };
    EXPECT_TRUE(noted("changed before any checkpoint after t = 0: tank.length"));
    EXPECT_TRUE(noted("starting again from t = 0 with the new config"));
}

TEST_F(StartOrResume, AChangedConfigWithOnlyTheCheckpointAtZeroStartsOverWithIt) {
    // a start that failed after its checkpoint at t = 0 (out of memory in its first steps,
    // a physics failure before the next checkpoint): a resume would start from t = 0 too
    write("config.yaml", cc_.config.canonical_yaml());
    write("checkpoints/checkpoint_000000000000.h5", "the state at t = 0");
    write("status.json", R"({"last_checkpoint": "run/checkpoints/checkpoint_000000000000.h5"})");
    cc_ = test::shipped_config("dam_break.yaml", {"tank.length=0.5"});
    EXPECT_EQ(decide().action, StartAction::kStartOverAtZero) << said_.str();
    // but not when status.json names a later one, its file since deleted
    write("status.json", R"({"last_checkpoint": "run/checkpoints/checkpoint_000000000100.h5"})");
    const auto start = decide();
    EXPECT_EQ(start.action, StartAction::kRefuse);
    EXPECT_TRUE(said("in keys that cannot change on restart")) << said_.str();
}

TEST_F(StartOrResume, ADirectoryAnotherRunHoldsIsBusy) {
    write("config.yaml", cc_.config.canonical_yaml());
    std::string holder, warning;
    const auto other = runtime::RunLock::acquire(dir_.root, holder, warning);
    ASSERT_TRUE(other);
    const auto start = decide();
    EXPECT_EQ(start.action, StartAction::kRefuse);
    EXPECT_EQ(start.refusal, runtime::kBusy);
    EXPECT_TRUE(said("is in use by another mixsph run")) << said_.str();
}

} // namespace
