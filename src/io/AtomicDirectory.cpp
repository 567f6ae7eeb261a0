// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/AtomicDirectory.hpp"

#include "core/Error.hpp"

#include <fstream>
#include <system_error>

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

void AtomicDirectory::commit() {
    if (committed_) return;
    std::error_code ec;
    const fs::path old = hiddenSibling(target_, ".old");
    const bool replacing = fs::exists(fs::symlink_status(target_, ec));
    if (replacing) {
        fs::remove_all(old, ec);
        fs::rename(target_, old, ec);
        if (ec)
            throw Error(str() << "cannot move \"" << target_.string() << "\" aside to \"" << old.string()
                              << "\": " << ec.message());
    }
    fs::rename(temporary_, target_, ec);
    if (ec) {
        const std::string why = ec.message();
        if (replacing) {
            std::error_code back;
            fs::rename(old, target_, back);  // put the complete old directory back
        }
        throw Error(str() << "cannot rename \"" << temporary_.string() << "\" to \"" << target_.string()
                          << "\": " << why);
    }
    committed_ = true;
    if (replacing) fs::remove_all(old, ec);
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
