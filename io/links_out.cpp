#include "io/links_out.hpp"

#include <algorithm>
#include <filesystem>

namespace fs = std::filesystem;

namespace mixsph::io {

namespace {

bool is_within(const fs::path& p, const fs::path& base) {
    auto b = base.begin(), q = p.begin();
    for (; b != base.end(); ++b, ++q)
        if (q == p.end() || *q != *b) return false;
    return true;
}

/// Where a link leads: its chain followed by hand, so that a dangling link (which a
/// run would create its file through) is judged by where it points, not where it is.
fs::path link_target(const fs::path& link, std::error_code& ec) {
    fs::path p = link;
    for (int hops = 0; hops < 40 && fs::is_symlink(fs::symlink_status(p, ec)); ++hops) {
        const fs::path t = fs::read_symlink(p, ec);
        if (ec) return {};
        p = t.is_absolute() ? t : p.parent_path() / t;
    }
    return fs::weakly_canonical(p, ec);
}

void walk(const fs::path& dir, const fs::path& base, int depth, std::vector<std::string>& out) {
    std::error_code ec;
    std::vector<fs::directory_entry> entries;
    for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec))
        entries.push_back(*it);
    std::sort(entries.begin(), entries.end());
    for (const auto& e : entries) {
        const fs::file_status s = e.symlink_status(ec);
        if (ec) continue;
        if (fs::is_symlink(s)) {
            const fs::path target = link_target(e.path(), ec);
            if (ec || !is_within(target, base))
                out.push_back(e.path().string() + " -> " +
                              (ec ? fs::read_symlink(e.path(), ec).string() : target.string()));
        } else if (fs::is_directory(s) && depth > 1) {
            walk(e.path(), base, depth - 1, out);
        }
    }
}

} // namespace

std::vector<std::string> links_out_of(const std::string& dir, int depth) {
    std::vector<std::string> out;
    std::error_code ec;
    const fs::path base = fs::canonical(dir, ec);
    if (ec || !fs::is_directory(base)) return out;
    walk(dir, base, depth, out);
    return out;
}

std::string links_out_refusal(const std::vector<std::string>& links, const std::string& what,
                              const std::string& dir) {
    const std::string& first = links.front();
    const auto arrow = first.find(" -> ");
    std::string text = first.substr(0, arrow) + " is a symbolic link to " +
                       first.substr(arrow + 4) + ", out of the " + what + " " + dir;
    if (links.size() > 1)
        text += " (and " + std::to_string(links.size() - 1) + " more such link" +
                (links.size() > 2 ? "s" : "") + ")";
    return text + ": refused, since mixsph would write or read there; give --follow-symlinks to "
                  "allow it";
}

} // namespace mixsph::io
