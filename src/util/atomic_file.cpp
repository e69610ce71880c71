#include "baryviz/util/atomic_file.hpp"

#include "baryviz/util/error.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <unistd.h>

namespace baryviz {

void write_file_atomically(const std::string& path, const std::function<void(std::ostream&)>& produce) {
    const std::string temporary = path + ".tmp." + std::to_string(::getpid());
    {
        std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
        if (!out) {
            throw InputError("cannot write '" + path + "': " + std::strerror(errno));
        }
        try {
            produce(out);
        } catch (...) {
            out.close();
            std::remove(temporary.c_str());
            throw;
        }
        out.flush();
        if (!out) {
            out.close();
            std::remove(temporary.c_str());
            throw InputError("cannot write '" + path + "': write failed (disk full?)");
        }
    }
    if (std::rename(temporary.c_str(), path.c_str()) != 0) {
        const int saved = errno;
        std::remove(temporary.c_str());
        throw InputError("cannot write '" + path + "': " + std::strerror(saved));
    }
}

void write_file_atomically(const std::string& path, std::string_view bytes) {
    write_file_atomically(path, [&](std::ostream& out) { out.write(bytes.data(), static_cast<std::streamsize>(bytes.size())); });
}

}  // namespace baryviz
