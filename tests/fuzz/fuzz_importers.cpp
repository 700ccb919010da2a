// libFuzzer target: bytes as a LAMMPS data file and as an extended XYZ file. Importers must
// answer with jam::InputError (naming the file), never crash.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>

#include "engine/errors.hpp"
#include "storage/lammps.hpp"
#include "storage/xyz.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    static const std::string path = "/tmp/jamscope_fuzz_" + std::to_string(getpid()) + ".txt";
    FILE* f = std::fopen(path.c_str(), "wb");
    if (!f) return 0;
    std::fwrite(data, 1, size, f);
    std::fclose(f);
    try {
        jam::io::LammpsReadOptions o;
        o.type_diameters = {{1, 1.0}, {2, 1.4}};
        (void)jam::io::read_lammps_data(path, o);
    } catch (const jam::InputError&) {
    }
    try {
        (void)jam::io::read_xyz(path);
    } catch (const jam::InputError&) {
    }
    return 0;
}
