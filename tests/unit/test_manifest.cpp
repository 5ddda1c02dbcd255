// The manifest's resolution into cases (docs/jobs.md): sweep x zip products in the
// order written, ids that follow the resolved config, duplicates run once, names that
// cannot escape the campaign root.
#include "jobs/manifest.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;
using namespace mixsph;

namespace {

/// This process's scratch directory, removed when the process ends: ctest runs each
/// test in a process of its own, and each left one behind in /tmp.
const fs::path& scratch_dir() {
    static const struct Scratch {
        fs::path path =
            fs::temp_directory_path() / ("mixsph_manifest_" + std::to_string(::getpid()));
        Scratch() { fs::create_directories(path); }
        ~Scratch() {
            std::error_code ec;
            fs::remove_all(path, ec);
        }
    } scratch;
    return scratch.path;
}

std::string write_manifest(const std::string& body) {
    const fs::path p = scratch_dir() / "m.yaml";
    std::ofstream(p) << "campaign: t\nroot: camp\nbase: " << MIXSPH_SOURCE_DIR
                     << "/configs/dam_break.yaml\n"
                     << body;
    return p.string();
}

} // namespace

TEST(Manifest, SweepTimesZipInTheOrderWritten) {
    const auto m = jobs::load_manifest(
        write_manifest("sweep:\n  water.viscosity: [0.001, 0.002]\n  water.density: [1000, 1010]\n"
                       "zip:\n  water.delta: [0.1, 0.2]\n  soil.cohesion: [0, 10]\n"));
    ASSERT_EQ(m.cases.size(), 8u); // 2 x 2 sweep x 2 zipped rows
    EXPECT_EQ(m.cases[0].spec.name, "viscosity_0.001_density_1000_delta_0.1_cohesion_0");
    EXPECT_EQ(m.cases[1].spec.name, "viscosity_0.001_density_1000_delta_0.2_cohesion_10");
    EXPECT_EQ(m.cases[2].spec.name, "viscosity_0.001_density_1010_delta_0.1_cohesion_0");
    EXPECT_EQ(m.cases[7].spec.parameters.at("water.viscosity"), "0.002");
    EXPECT_EQ(m.cases[1].spec.parameters.at("soil.cohesion"), "10");
    for (const auto& c : m.cases) {
        EXPECT_EQ(c.id.size(), 12u);
        EXPECT_EQ(fs::path(c.dir).parent_path(), fs::path(m.root));
        EXPECT_EQ(fs::path(c.dir).filename().string(), c.spec.name + "-" + c.id.substr(0, 8));
    }
}

TEST(Manifest, IdFollowsTheResolvedConfigNotTheSpelling) {
    // 1.0e-3 and 0.001 are the same value: the same resolved config, one case
    const auto m = jobs::load_manifest(
        write_manifest("cases:\n  - name: a\n    set: {water.viscosity: 1.0e-3}\n  - name: b\n    "
                       "set: {water.viscosity: "
                       "0.001}\n  - name: c\n    set: {water.viscosity: 0.002}\n"));
    ASSERT_EQ(m.cases.size(), 2u);
    EXPECT_EQ(m.cases[0].spec.name, "a");
    EXPECT_EQ(m.cases[1].spec.name, "c");
    ASSERT_EQ(m.duplicates.size(), 1u);
    EXPECT_NE(m.duplicates[0].find("case b resolves to the same config as case a"),
              std::string::npos);
    const auto again = jobs::load_manifest(
        write_manifest("cases:\n  - name: c\n    set: {water.viscosity: 0.002}\n"));
    EXPECT_EQ(again.cases[0].id, m.cases[1].id);
}

TEST(Manifest, ARenamedCaseGoesOnInTheDirectoryItRanIn) {
    const auto first = jobs::load_manifest(
        write_manifest("cases:\n  - {name: old, set: {water.viscosity: 0.002}}\n"));
    const std::string old_dir = first.cases.at(0).dir, id = first.cases.at(0).id;
    fs::create_directories(old_dir);
    std::ofstream(fs::path(old_dir) / "job.json")
        << "{\"id\": \"" << id << "\", \"name\": \"old\"}";
    // a directory with the same 8 digits but another id is not taken for it
    fs::create_directories(fs::path(first.root) / ("other-" + id.substr(0, 8)));
    std::ofstream(fs::path(first.root) / ("other-" + id.substr(0, 8)) / "job.json")
        << "{\"id\": \"" << id.substr(0, 8) << "ffff\"}";
    const auto renamed = jobs::load_manifest(write_manifest(
        "cases:\n  - {name: new, set: {water.viscosity: 0.002}}\n  - {name: fresh, set: "
        "{water.viscosity: 0.003}}\n"));
    ASSERT_EQ(renamed.cases.size(), 2u);
    EXPECT_EQ(renamed.cases[0].id, id);
    EXPECT_EQ(renamed.cases[0].dir, old_dir);
    EXPECT_EQ(fs::path(renamed.cases[1].dir).filename().string(),
              "fresh-" + renamed.cases[1].id.substr(0, 8));
    ASSERT_EQ(renamed.duplicates.size(), 1u);
    EXPECT_NE(
        renamed.duplicates[0].find("case new ran before under another name: it goes on in old-"),
        std::string::npos);
    fs::remove_all(first.root);
}

TEST(Manifest, ACaseConfigGivenAsAManifestIsOneErrorThatSaysSo) {
    try {
        jobs::load_manifest(std::string(MIXSPH_SOURCE_DIR) + "/configs/dam_break.yaml");
        FAIL() << "a case config was read as a manifest";
    } catch (const io::ConfigErrors& e) {
        ASSERT_EQ(e.errors.size(), 1u);
        EXPECT_EQ(e.errors[0].key, "case");
        EXPECT_NE(e.errors[0].message.find("run it with `mixsph run"), std::string::npos);
    }
}

TEST(Manifest, UnsafeNamesAreRefused) {
    for (const char* name : {"../x", "/abs", "a/b", ".hidden", "-opt", "sp ace", ""})
        EXPECT_FALSE(jobs::is_safe_name(name)) << name;
    EXPECT_TRUE(jobs::is_safe_name("k_5.0e-3"));
    EXPECT_THROW(jobs::load_manifest(write_manifest("cases:\n  - name: ../../etc\n")),
                 io::ConfigErrors);
}

TEST(Manifest, AManifestThatCannotBeReadSaysWhy) {
    const auto message = [](const std::string& path) {
        try {
            jobs::load_manifest(path);
        } catch (const io::ConfigErrors& e) {
            return e.errors.at(0).format();
        }
        return std::string("no error");
    };
    EXPECT_EQ(message("no/such/m.yaml"),
              "no/such/m.yaml: cannot read the manifest (No such file or directory)");
    EXPECT_EQ(message(fs::temp_directory_path().string()),
              fs::temp_directory_path().string() +
                  ": cannot read the manifest (it is a directory)");
}

TEST(Manifest, ATwiceUsedNameIsReportedWhereItIsWrittenTheSecondTime) {
    // line 8, the second "- name: dup"; it pointed at the defaults' set: line, which names no case
    const std::string path = write_manifest("defaults:\n  set: {time.end: 0.1}\n"
                                            "cases:\n  - name: dup\n  - name: dup\n");
    try {
        jobs::load_manifest(path);
        FAIL() << "a manifest naming two cases alike loaded";
    } catch (const io::ConfigErrors& e) {
        ASSERT_EQ(e.errors.size(), 1u);
        EXPECT_EQ(e.errors[0].format(), path + ":8:11: name: two cases are named 'dup'");
    }
}

TEST(Manifest, CasesThatDifferOnlyInWhatAResumeMayChangeAreRefused) {
    // the id leaves out time.end and the output cadence (a campaign's end moved on keeps
    // its cases), so two such cases would share one run directory
    const std::string path = write_manifest("sweep:\n  time.end: [0.1, 0.2]\n");
    try {
        jobs::load_manifest(path);
        FAIL() << "two cases sharing one run loaded";
    } catch (const io::ConfigErrors& e) {
        ASSERT_EQ(e.errors.size(), 1u);
        EXPECT_NE(e.errors[0].format().find(
                      "case end_0.2 is case end_0.1 with only what a resume may change changed "
                      "(time.end: was 0.1, now 0.2)"),
                  std::string::npos)
            << e.errors[0].format();
    }
}

TEST(Manifest, WhatYamlWouldDropSilentlyIsAnErrorAtItsLine) {
    // node[key] finds the first of two equal keys, Load the first of two documents, and
    // a "\0" escape cut base: short: each is refused where it is written
    const auto errors = [](const std::string& body) {
        try {
            jobs::load_manifest(write_manifest(body));
        } catch (const io::ConfigErrors& e) {
            std::string s;
            for (const auto& x : e.errors)
                s += x.format().substr(x.format().find("m.yaml")) + "\n";
            return s;
        }
        return std::string("no error");
    };
    const std::string sweep = "sweep:\n  water.viscosity: [0.001, 0.002]\n";
    EXPECT_NE(errors(sweep + "sweep:\n  water.viscosity: [0.003]\n")
                  .find("m.yaml:6:1: sweep: duplicate key (first set at line 4)"),
              std::string::npos);
    EXPECT_NE(errors(sweep + "...\nsweep:\n  water.viscosity: [0.003]\n")
                  .find("m.yaml:6:1: sweep: a second YAML document"),
              std::string::npos);
    EXPECT_EQ(errors(sweep + "---\n"), "no error"); // an empty document drops nothing
    EXPECT_NE(errors("cases:\n  - name: \"a\\0b\"\n")
                  .find("m.yaml:5:11: cases[0].name: the value holds a NUL byte"),
              std::string::npos);
}
