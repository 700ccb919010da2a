#include "storage/checkpoint.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <mutex>

#include "engine/errors.hpp"
#include "storage/hdf5_handles.hpp"

namespace jam::io {

namespace fs = std::filesystem;

namespace {

template <class M>
std::vector<std::string> keys_of(const M& m) {
    std::vector<std::string> k;
    for (const auto& kv : m) k.push_back(kv.first);
    return k;
}

void write_body(hid_t root, const Checkpoint& c, const std::string& p) {
    const Configuration& cf = c.config;
    const auto n = static_cast<hsize_t>(cf.size());
    if (cf.positions.cols() != cf.size() || cf.images.cols() != cf.size() ||
        cf.species.size() != cf.size())
        throw InputError(p + ": checkpoint configuration has inconsistent array sizes");
    h5::write_attr_ints(root, "schema_version", {kCheckpointSchemaVersion}, p);
    h5::write_attr_string(root, "kind", "jamscope checkpoint", p);
    h5::write_attr_string(root, "program_version", JAM_VERSION, p);
    h5::Group g = h5::create_group(root, "config", p);
    h5::write_array(g.get(), "positions", h5::Type::F64, {n, 2}, cf.positions.data(), p);
    h5::write_array(g.get(), "images", h5::Type::I32, {n, 2}, cf.images.data(), p);
    h5::write_array(g.get(), "diameters", h5::Type::F64, {n}, cf.diameters.data(), p);
    h5::write_array(g.get(), "species", h5::Type::I32, {n}, cf.species.data(), p);
    const double box[3] = {cf.box.lx(), cf.box.ly(), cf.box.strain()};
    h5::write_array(g.get(), "box", h5::Type::F64, {3}, box, p);  // L_x, L_y, gamma
    h5::write_string(root, "protocol", c.protocol, p);
    const std::int64_t rf = c.run_frames;
    h5::write_array(root, "run_frames", h5::Type::I64, {}, &rf, p);
    // Maps as parallel key / value arrays, so keys may hold any characters (even '/').
    {
        h5::Group m = h5::create_group(root, "numbers", p);
        std::vector<double> v;
        for (const auto& kv : c.numbers) v.push_back(kv.second);
        h5::write_strings(m.get(), "keys", keys_of(c.numbers), p);
        h5::write_array(m.get(), "values", h5::Type::F64, {v.size()}, v.data(), p);
    }
    {
        h5::Group m = h5::create_group(root, "integers", p);
        std::vector<std::int64_t> v;
        for (const auto& kv : c.integers) v.push_back(kv.second);
        h5::write_strings(m.get(), "keys", keys_of(c.integers), p);
        h5::write_array(m.get(), "values", h5::Type::I64, {v.size()}, v.data(), p);
    }
    {
        h5::Group m = h5::create_group(root, "texts", p);
        std::vector<std::string> v;
        for (const auto& kv : c.texts) v.push_back(kv.second);
        h5::write_strings(m.get(), "keys", keys_of(c.texts), p);
        h5::write_strings(m.get(), "values", v, p);
    }
    {
        h5::Group m = h5::create_group(root, "arrays", p);
        std::vector<double> flat;
        std::vector<std::int64_t> offsets{0};
        for (const auto& kv : c.arrays) {
            flat.insert(flat.end(), kv.second.begin(), kv.second.end());
            offsets.push_back(static_cast<std::int64_t>(flat.size()));
        }
        h5::write_strings(m.get(), "keys", keys_of(c.arrays), p);
        h5::write_array(m.get(), "offsets", h5::Type::I64, {offsets.size()}, offsets.data(), p);
        h5::write_array(m.get(), "values", h5::Type::F64, {flat.size()}, flat.data(), p);
    }
}

void fsync_path(const std::string& path, bool directory, const std::string& what) {
    const int fd = ::open(path.c_str(), directory ? O_RDONLY | O_DIRECTORY : O_RDONLY);
    if (fd < 0) return;  // best effort for the directory; the data file was just written
    const int rc = ::fsync(fd);
    const int err = errno;
    ::close(fd);
    if (rc != 0 && !directory)
        throw InputError(what + ": cannot sync to disk: " + std::strerror(err));
}

}  // namespace

void write_checkpoint(const std::string& path, const Checkpoint& ckpt) {
    h5::quiet();
    static std::atomic<unsigned> counter{0};
    const std::string tmp = path + ".tmp-" + std::to_string(::getpid()) + "-" +
                            std::to_string(counter.fetch_add(1));
    std::error_code ec;
    if (fs::is_directory(path, ec)) throw InputError(path + ": is a directory");
    try {
        h5::File f = h5::create_file(tmp, false);
        write_body(f.get(), ckpt, tmp);
        h5::flush(f.get(), tmp);
        if (!f.reset()) h5::fail(tmp, "cannot close checkpoint (disk full?)");
        fsync_path(tmp, false, tmp);
        if (std::rename(tmp.c_str(), path.c_str()) != 0)
            throw InputError(path + ": cannot move checkpoint into place: " +
                             std::strerror(errno));
    } catch (const InputError& e) {
        fs::remove(tmp, ec);
        // Name the final path: the temporary is an implementation detail.
        throw InputError(path + ": checkpoint not written: " + e.what());
    }
    const fs::path dir = fs::path(path).parent_path();
    fsync_path(dir.empty() ? "." : dir.string(), true, path);
}

namespace {

template <class T>
std::vector<T> read_vec(hid_t loc, const std::string& name, const std::string& p) {
    h5::Dataset d = h5::open_dataset(loc, name, p);
    return h5::read_all<T>(d.get(), p);
}

}  // namespace

Checkpoint read_checkpoint(const std::string& path) {
    const std::string& p = path;
    h5::File f = h5::open_file(path, false);
    const hid_t root = f.get();
    if (!h5::has_attr(root, "kind") || h5::read_attr_string(root, "kind", p) != "jamscope checkpoint")
        throw InputError(p + ": not a jamscope checkpoint");
    const auto v = h5::read_attr_ints(root, "schema_version", p);
    if (v.size() != 1 || v[0] != kCheckpointSchemaVersion)
        throw InputError(p + ": unsupported checkpoint schema version " +
                         (v.empty() ? std::string("?") : std::to_string(v[0])) +
                         " (this jamscope reads version " +
                         std::to_string(kCheckpointSchemaVersion) + ")");
    Checkpoint c;
    h5::Group g = h5::open_group(root, "config", p);
    const auto pos = read_vec<double>(g.get(), "positions", p);
    const auto img = read_vec<int>(g.get(), "images", p);
    const auto dia = read_vec<double>(g.get(), "diameters", p);
    const auto spc = read_vec<int>(g.get(), "species", p);
    const auto box = read_vec<double>(g.get(), "box", p);
    const auto n = static_cast<Eigen::Index>(dia.size());
    if (pos.size() != 2 * dia.size() || img.size() != 2 * dia.size() || spc.size() != dia.size() ||
        box.size() != 3)
        throw InputError(p + ": checkpoint configuration arrays have inconsistent sizes");
    c.config.positions = Eigen::Map<const Positions>(pos.data(), 2, n);
    c.config.images = Eigen::Map<const Images>(img.data(), 2, n);
    c.config.diameters = Eigen::Map<const VecX>(dia.data(), n);
    c.config.species = Eigen::Map<const Eigen::VectorXi>(spc.data(), n);
    try {
        c.config.box = Box(box[0], box[1], box[2]);
    } catch (const InputError& e) {
        throw InputError(p + ": " + e.what());
    }
    throw_if_problems(c.config.problems(), p + ": checkpoint configuration");
    c.protocol = h5::read_string(root, "protocol", p);
    c.run_frames = static_cast<long>(read_vec<std::int64_t>(root, "run_frames", p).at(0));

    auto keys = [&](const char* grp) {
        h5::Group m = h5::open_group(root, grp, p);
        return h5::read_strings(m.get(), "keys", p);
    };
    auto values_size_check = [&](size_t a, size_t b, const char* grp) {
        if (a != b) throw InputError(p + ": checkpoint /" + grp + " keys and values differ in length");
    };
    {
        const auto k = keys("numbers");
        h5::Group m = h5::open_group(root, "numbers", p);
        const auto val = read_vec<double>(m.get(), "values", p);
        values_size_check(k.size(), val.size(), "numbers");
        for (size_t i = 0; i < k.size(); ++i) c.numbers[k[i]] = val[i];
    }
    {
        const auto k = keys("integers");
        h5::Group m = h5::open_group(root, "integers", p);
        const auto val = read_vec<std::int64_t>(m.get(), "values", p);
        values_size_check(k.size(), val.size(), "integers");
        for (size_t i = 0; i < k.size(); ++i) c.integers[k[i]] = val[i];
    }
    {
        const auto k = keys("texts");
        h5::Group m = h5::open_group(root, "texts", p);
        const auto val = h5::read_strings(m.get(), "values", p);
        values_size_check(k.size(), val.size(), "texts");
        for (size_t i = 0; i < k.size(); ++i) c.texts[k[i]] = val[i];
    }
    {
        const auto k = keys("arrays");
        h5::Group m = h5::open_group(root, "arrays", p);
        const auto off = read_vec<std::int64_t>(m.get(), "offsets", p);
        const auto val = read_vec<double>(m.get(), "values", p);
        values_size_check(k.size() + 1, off.size(), "arrays");
        for (size_t i = 0; i < k.size(); ++i) {
            if (off[i] < 0 || off[i] > off[i + 1] || off[i + 1] > static_cast<long>(val.size()))
                throw InputError(p + ": checkpoint /arrays offsets are corrupt");
            c.arrays[k[i]].assign(val.begin() + off[i], val.begin() + off[i + 1]);
        }
    }
    return c;
}

std::string write_trained_state(const std::string& dir, double phi_max, int seed_index,
                                std::uint64_t seed, const Configuration& at_phi_j0,
                                double phi_j0) {
    static std::mutex mu;  // the HDF5 library may be built without thread safety
    char name[96];
    std::snprintf(name, sizeof name, "phimax-%.6g_seed-%d.ckpt", phi_max, seed_index);
    const std::string path = (std::filesystem::path(dir) / name).string();
    Checkpoint ck;
    ck.config = at_phi_j0;
    ck.protocol = "phi_j0_state";
    ck.numbers["phi_j0"] = phi_j0;
    ck.numbers["phi_max"] = phi_max;
    ck.integers["seed_index"] = seed_index;
    ck.integers["seed"] = static_cast<std::int64_t>(seed);
    std::lock_guard lock(mu);
    write_checkpoint(path, ck);
    return path;
}

}  // namespace jam::io
