#include "io/series_writer.hpp"

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <sys/stat.h>
#include <unistd.h>

namespace mixsph::io {

SeriesWriter::SeriesWriter(const std::string& path, const std::vector<std::string>& columns)
    : columns_(columns.size()), path_(path) {
    struct stat st {};
    const bool exists = ::stat(path.c_str(), &st) == 0 && st.st_size > 0;
    f_ = std::fopen(path.c_str(), "a");
    if (!f_) throw std::runtime_error("cannot open " + path + ": " + std::strerror(errno));
    if (!exists) {
        for (std::size_t i = 0; i < columns.size(); ++i)
            std::fprintf(f_, "%s%s", i ? "," : "", columns[i].c_str());
        std::fprintf(f_, "\n");
        std::fflush(f_);
    }
}

SeriesWriter::~SeriesWriter() {
    if (f_) std::fclose(f_);
}

void SeriesWriter::row(const std::vector<double>& values) {
    if (values.size() != columns_)
        throw std::logic_error("series row has the wrong number of columns");
    for (std::size_t i = 0; i < values.size(); ++i)
        std::fprintf(f_, "%s%.17g", i ? "," : "", values[i]);
    std::fprintf(f_, "\n");
    if (std::fflush(f_) != 0 || std::ferror(f_))
        throw std::runtime_error("cannot write " + path_ + ": " + std::strerror(errno));
}

std::int64_t SeriesWriter::sync() {
    if (std::fflush(f_) != 0 || ::fsync(fileno(f_)) != 0)
        throw std::runtime_error("cannot sync " + path_ + ": " + std::strerror(errno));
    return static_cast<std::int64_t>(std::ftell(f_));
}

} // namespace mixsph::io
