// truncate_run_file: cut a run file back to its first n observable rows, for resume.
#include <algorithm>

#include "engine/errors.hpp"
#include "storage/hdf5_handles.hpp"
#include "storage/run_layout.hpp"
#include "storage/run_writer.hpp"

namespace jam::io {

void truncate_run_file(const std::string& path, long n_frames) {
    h5::File file = h5::open_file(path, true);
    const hid_t root = file.get();
    const auto v = h5::read_attr_ints(root, "schema_version", path);
    if (v.size() != 1 || v[0] != kRunSchemaVersion)
        throw InputError(path + ": unsupported run-file schema version " +
                         (v.empty() ? std::string("?") : std::to_string(v[0])));
    layout::require_scalars(root, path, "resumed (cut back and appended to)");
    const std::string obs = std::string(layout::kObservables) + "/";
    std::vector<std::string> obs_sets = {obs + layout::scalars()[0].name + "/step",
                                         obs + layout::scalars()[0].name + "/time"};
    for (const auto& s : layout::scalars()) obs_sets.push_back(obs + s.name + "/value");
    for (const char* s : {layout::kStress, layout::kStopReason, layout::kProtocol})
        obs_sets.push_back(obs + s + "/value");
    for (const auto& s : layout::rigidity_scalars())
        if (h5::exists(root, obs + s.name + "/value")) obs_sets.push_back(obs + s.name + "/value");
    std::vector<h5::Dataset> sets;
    hsize_t have = h5::shape(h5::open_dataset(root, obs_sets[0], path).get(), path).at(0);
    for (const auto& rel : obs_sets) {
        sets.push_back(h5::open_dataset(root, rel, path));
        have = std::min(have, h5::shape(sets.back().get(), path).at(0));
    }
    const auto committed = h5::read_attr_ints(root, layout::kCommitted, path);
    if (committed.size() == 1 && committed[0] >= 0)
        have = std::min<hsize_t>(have, static_cast<hsize_t>(committed[0]));
    if (n_frames < 0 || static_cast<hsize_t>(n_frames) > have)
        throw InputError(path + ": cannot keep " + std::to_string(n_frames) +
                         " frames: the run file has " + std::to_string(have));
    const auto keep = static_cast<hsize_t>(n_frames);
    std::int64_t last_step = -1;
    bool any = keep > 0;
    if (any) last_step = h5::read_rows<std::int64_t>(sets[0].get(), keep - 1, 1, path)[0];
    for (auto& d : sets) h5::set_rows(d.get(), keep, path);

    const std::string disks = std::string(layout::kParticles) + "/";
    if (h5::exists(root, disks + "position")) {
        const std::string con = std::string(layout::kContacts) + "/";
        std::vector<h5::Dataset> frame_sets;
        for (const char* rel : {"position/step", "position/time", "position/value", "image/value",
                                "species/value", "diameter/value", "box/edges/value"})
            frame_sets.push_back(h5::open_dataset(root, disks + rel, path));
        h5::Dataset off = h5::open_dataset(root, con + "offset", path);
        h5::Dataset cnt = h5::open_dataset(root, con + "count", path);
        hsize_t np = std::min(h5::shape(off.get(), path)[0], h5::shape(cnt.get(), path)[0]);
        for (auto& d : frame_sets) np = std::min(np, h5::shape(d.get(), path)[0]);
        const auto psteps = h5::read_rows<std::int64_t>(frame_sets[0].get(), 0, np, path);
        hsize_t kp = 0;
        while (any && kp < np && psteps[kp] <= last_step) ++kp;
        std::int64_t m = 0;
        if (kp > 0)
            m = h5::read_rows<std::int64_t>(off.get(), kp - 1, 1, path)[0] +
                h5::read_rows<std::int64_t>(cnt.get(), kp - 1, 1, path)[0];
        for (auto& d : frame_sets) h5::set_rows(d.get(), kp, path);
        h5::set_rows(off.get(), kp, path);
        h5::set_rows(cnt.get(), kp, path);
        for (const char* rel : {"value", "force", "overlap", "rij"}) {
            h5::Dataset d = h5::open_dataset(root, con + rel, path);
            h5::set_rows(d.get(), static_cast<hsize_t>(m), path);
        }
    }
    h5::write_attr_ints(root, layout::kCommitted, {static_cast<int>(keep)}, path);
    h5::flush(root, path);
    sets.clear();
    if (!file.reset()) h5::fail(path, "cannot close run file after truncation");
}

}  // namespace jam::io
