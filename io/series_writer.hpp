#pragma once
// DIR/series.csv: one row per output time with global diagnostics. Rows are flushed as
// they are written so a run that dies leaves every completed row readable.
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

namespace mixsph::io {

class SeriesWriter {
  public:
    /// Creates the file with `columns` as header (or appends to an existing one).
    SeriesWriter(const std::string& path, const std::vector<std::string>& columns);
    ~SeriesWriter();
    SeriesWriter(const SeriesWriter&) = delete;
    SeriesWriter& operator=(const SeriesWriter&) = delete;

    void row(const std::vector<double>& values);
    /// Flushes and fsyncs; returns the file size in bytes (recorded in checkpoints).
    std::int64_t sync();

  private:
    std::FILE* f_ = nullptr;
    std::size_t columns_ = 0;
    std::string path_;
};

} // namespace mixsph::io
