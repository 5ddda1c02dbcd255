#include "app/version_text.hpp"

#include "mixsph/build_info.hpp"

#include <Eigen/Core>
#include <H5public.h>
#include <spdlog/version.h>

namespace mixsph::app {

std::string version_text() {
    unsigned maj, min, rel;
    H5get_libversion(&maj, &min, &rel);
    std::string s =
        std::string("mixsph ") + build::kVersion + "\n" + "git revision: " + build::kGitRevision +
        "\n" + "build type: " + build::kBuildType + "\n" + "compiler: " + build::kCompiler + "\n";
    s += "HDF5 " + std::to_string(maj) + "." + std::to_string(min) + "." + std::to_string(rel) +
         ", spdlog " + std::to_string(SPDLOG_VER_MAJOR) + "." + std::to_string(SPDLOG_VER_MINOR) +
         "." + std::to_string(SPDLOG_VER_PATCH) + ", Eigen " + std::to_string(EIGEN_WORLD_VERSION) +
         "." + std::to_string(EIGEN_MAJOR_VERSION) + "." + std::to_string(EIGEN_MINOR_VERSION) +
         ", yaml-cpp 0.7\n";
    return s;
}

} // namespace mixsph::app
