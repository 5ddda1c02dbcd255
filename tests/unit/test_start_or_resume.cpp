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
    EXPECT_FALSE(start.lock); // nothing to lock yet: run_command locks what it creates
    EXPECT_FALSE(start.point);
    EXPECT_EQ(said_.str(), "");
    EXPECT_FALSE(fs::exists(dir_.root));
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
    cc_ = test::shipped_config("dam_break.yaml", {"tank.length=0.5"});
    const auto start = decide();
    EXPECT_EQ(start.action, StartAction::kRefuse);
    EXPECT_EQ(start.refusal, runtime::kBadInput);
    EXPECT_TRUE(said("in keys that cannot change on restart")) << said_.str();
    EXPECT_TRUE(said("tank.length")) << said_.str();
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
