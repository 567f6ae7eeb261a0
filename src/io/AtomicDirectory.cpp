// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/AtomicDirectory.hpp"

#include <fcntl.h>
#include <stdio.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "core/Error.hpp"

#include <algorithm>
#include <atomic>
#include <fstream>
#include <system_error>
#include <thread>

namespace era {

namespace fs = std::filesystem;

namespace {

/// `dir/name` -> `dir/.name<suffix>`; a trailing separator is ignored.
fs::path hiddenSibling(const fs::path& target, const std::string& suffix) {
    fs::path t = target.lexically_normal();
    if (t.filename().empty()) t = t.parent_path();
    return t.parent_path() / ("." + t.filename().string() + suffix);
}

fs::path normalised(const fs::path& target) {
    fs::path t = target.lexically_normal();
    if (t.filename().empty()) t = t.parent_path();
    return t;
}

}  // namespace

AtomicDirectory::AtomicDirectory(const fs::path& target)
    : target_(normalised(target)), temporary_(hiddenSibling(target, ".writing")) {
    if (target_.filename().empty() || target_.filename() == "." || target_.filename() == "..")
        throw Error(str() << "cannot write directory \"" << target.string() << "\": it has no name");
    std::error_code ec;
    fs::remove_all(temporary_, ec);  // left over from an interrupted run
    fs::create_directories(temporary_, ec);
    if (ec)
        throw Error(str() << "cannot create directory \"" << temporary_.string() << "\" (writing \""
                          << target_.string() << "\"): " << ec.message());
}

AtomicDirectory::~AtomicDirectory() {
    if (committed_) return;
    std::error_code ec;
    fs::remove_all(temporary_, ec);
}

namespace {
/// fsync a file or directory; errors are ignored (a best effort on file systems without it).
void syncPath(const fs::path& p) {
    const int fd = ::open(p.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) return;
    ::fsync(fd);
    ::close(fd);
}

/// fsync every file under `dir`, then its directories and `dir`. The files are synced by
/// `syncThreads` threads at once: an fsync mostly waits for the disk, and concurrent ones share
/// the journal's commits (docs/performance.md, "Output", has the measured gain).
void syncTree(const fs::path& dir) {
    constexpr std::size_t syncThreads = 4;
    std::error_code ec;
    std::vector<fs::path> files, directories;
    for (auto it = fs::recursive_directory_iterator(dir, ec); !ec && it != fs::recursive_directory_iterator();
         it.increment(ec)) {
        if (it->is_regular_file(ec)) files.push_back(it->path());
        else if (it->is_directory(ec)) directories.push_back(it->path());
    }
    std::atomic<std::size_t> next{0};
    auto work = [&] {
        for (std::size_t k; (k = next++) < files.size();) syncPath(files[k]);
    };
    std::vector<std::thread> threads;
    for (std::size_t t = 1; t < std::min(syncThreads, files.size()); ++t) {
        try {
            threads.emplace_back(work);
        } catch (const std::system_error&) {
            break;  // no thread to be had: this one syncs the rest
        }
    }
    work();
    for (std::thread& t : threads) t.join();
    for (const fs::path& d : directories) syncPath(d);
    syncPath(dir);
}
}  // namespace

void AtomicDirectory::commit() {
    if (committed_) return;
    std::error_code ec;
    // The new directory's contents reach the disk before it takes the target's name.
    syncTree(temporary_);
    const bool replacing = fs::exists(fs::symlink_status(target_, ec));
    if (replacing) {
        // Swap the complete new directory and the complete old one in one atomic step: at every
        // moment a complete directory carries the name (a kill -9 here loses nothing).
        if (::renameat2(AT_FDCWD, temporary_.c_str(), AT_FDCWD, target_.c_str(), RENAME_EXCHANGE) != 0)
            throw Error(str() << "cannot exchange \"" << temporary_.string() << "\" with \"" << target_.string()
                              << "\": " << std::strerror(errno));
        committed_ = true;
        syncPath(target_.parent_path().empty() ? fs::path(".") : target_.parent_path());
        fs::remove_all(temporary_, ec);  // now the old directory
        return;
    }
    fs::rename(temporary_, target_, ec);
    if (ec)
        throw Error(str() << "cannot rename \"" << temporary_.string() << "\" to \"" << target_.string()
                          << "\": " << ec.message());
    committed_ = true;
    syncPath(target_.parent_path().empty() ? fs::path(".") : target_.parent_path());
}

std::vector<std::string> AtomicDirectory::removeLeftovers(const fs::path& parent) {
    static const std::string suffix = ".writing";
    std::vector<std::string> removed;
    std::error_code ec;
    for (auto it = fs::directory_iterator(parent, ec); !ec && it != fs::directory_iterator(); it.increment(ec)) {
        const std::string name = it->path().filename().string();
        if (name.size() > 1 + suffix.size() && name[0] == '.' && name.ends_with(suffix) && it->is_directory(ec))
            removed.push_back(name);
    }
    std::sort(removed.begin(), removed.end());
    for (const auto& name : removed) fs::remove_all(parent / name, ec);
    return removed;
}

void AtomicDirectory::writeFile(const fs::path& file, const std::string& content) {
    std::error_code ec;
    const fs::path target = normalised(file);
    if (target.has_parent_path()) fs::create_directories(target.parent_path(), ec);
    const fs::path temporary = hiddenSibling(target, ".writing");
    {
        std::ofstream os(temporary, std::ios::binary | std::ios::trunc);
        if (!os) throw Error(str() << "cannot open \"" << temporary.string() << "\" for writing");
        os.write(content.data(), static_cast<std::streamsize>(content.size()));
        os.flush();
        if (!os) {
            os.close();
            fs::remove(temporary, ec);
            throw Error(str() << "cannot write \"" << temporary.string() << "\" (disk full?)");
        }
    }
    fs::rename(temporary, target, ec);
    if (ec) {
        const std::string why = ec.message();
        fs::remove(temporary, ec);
        throw Error(str() << "cannot rename \"" << temporary.string() << "\" to \"" << target.string()
                          << "\": " << why);
    }
}

}  // namespace era
