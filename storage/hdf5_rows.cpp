// Extendible ("one row per frame") datasets and whole-dataset reads.
#include <algorithm>
#include <cstring>
#include <numeric>

#include "engine/errors.hpp"
#include "storage/hdf5_handles.hpp"

namespace jam::io::h5 {

PropList write_through_access() {
    // No raw-data chunk cache: every H5Dwrite reaches the file at once, so a write that fails
    // (disk full) fails in H5Dwrite, before the frame's metadata is flushed, and the file on
    // disk keeps the state of the previous flush.
    PropList dapl(H5Pcreate(H5P_DATASET_ACCESS));
    H5Pset_chunk_cache(dapl.get(), 0, 0, 1.0);
    return dapl;
}

namespace {

hsize_t product(const std::vector<hsize_t>& v) {
    return std::accumulate(v.begin(), v.end(), hsize_t{1}, std::multiplies<>());
}

Dataset create_rows_typed(hid_t loc, const std::string& name, hid_t ftype,
                          const std::vector<hsize_t>& inner, hsize_t chunk_rows, int deflate,
                          const std::string& file) {
    std::vector<hsize_t> dims{0}, maxdims{H5S_UNLIMITED}, chunk{std::max<hsize_t>(chunk_rows, 1)};
    for (hsize_t d : inner) {
        dims.push_back(d);
        maxdims.push_back(d);
        chunk.push_back(std::max<hsize_t>(d, 1));
    }
    Dataspace space(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), maxdims.data()));
    PropList dcpl(H5Pcreate(H5P_DATASET_CREATE));
    H5Pset_chunk(dcpl.get(), static_cast<int>(chunk.size()), chunk.data());
    if (deflate > 0) {
        H5Pset_shuffle(dcpl.get());
        H5Pset_deflate(dcpl.get(), static_cast<unsigned>(std::min(deflate, 9)));
    }
    PropList dapl = write_through_access();
    Dataset d(H5Dcreate2(loc, name.c_str(), ftype, space.get(), H5P_DEFAULT, dcpl.get(),
                         dapl.get()));
    if (!d.valid()) fail(file, "cannot create dataset " + name + " in " + name_of(loc));
    return d;
}

Datatype fixed_string(size_t width) {
    Datatype t(H5Tcopy(H5T_C_S1));
    H5Tset_size(t.get(), std::max<size_t>(width, 1));
    H5Tset_strpad(t.get(), H5T_STR_NULLPAD);
    return t;
}

// Selects rows [first, first+count) of dset in a file space; returns (file space, memory space).
std::pair<Dataspace, Dataspace> select_rows(hid_t dset, hsize_t first, hsize_t count,
                                            const std::string& file) {
    Dataspace fspace(H5Dget_space(dset));
    const int rank = H5Sget_simple_extent_ndims(fspace.get());
    if (rank < 1) throw InputError(file + ": dataset " + name_of(dset) + " is not an array");
    std::vector<hsize_t> dims(static_cast<size_t>(rank));
    H5Sget_simple_extent_dims(fspace.get(), dims.data(), nullptr);
    if (first + count > dims[0])
        throw InputError(file + ": dataset " + name_of(dset) + " has " + std::to_string(dims[0]) +
                         " rows, asked for rows up to " + std::to_string(first + count));
    std::vector<hsize_t> start(dims.size(), 0), cnt = dims;
    start[0] = first;
    cnt[0] = count;
    if (count > 0 &&
        H5Sselect_hyperslab(fspace.get(), H5S_SELECT_SET, start.data(), nullptr, cnt.data(),
                            nullptr) < 0)
        fail(file, "cannot select rows of " + name_of(dset));
    Dataspace mspace(H5Screate_simple(rank, cnt.data(), nullptr));
    return {std::move(fspace), std::move(mspace)};
}

}  // namespace

Dataset create_rows(hid_t loc, const std::string& name, Type t, const std::vector<hsize_t>& inner,
                    hsize_t chunk_rows, int deflate, const std::string& file) {
    return create_rows_typed(loc, name, file_type(t), inner, chunk_rows, deflate, file);
}

Dataset create_string_rows(hid_t loc, const std::string& name, size_t width, hsize_t chunk_rows,
                           int deflate, const std::string& file) {
    Datatype t = fixed_string(width);
    return create_rows_typed(loc, name, t.get(), {}, chunk_rows, deflate, file);
}

Dataset open_dataset(hid_t loc, const std::string& name, const std::string& file,
                     bool write_through) {
    quiet();
    if (!exists(loc, name))
        throw InputError(file + ": missing dataset " + name + " in " + name_of(loc));
    PropList dapl = write_through ? write_through_access() : PropList();
    Dataset d(H5Dopen2(loc, name.c_str(), write_through ? dapl.get() : H5P_DEFAULT));
    if (!d.valid()) fail(file, "cannot open dataset " + name + " in " + name_of(loc));
    return d;
}

std::vector<hsize_t> shape(hid_t dset, const std::string& file) {
    Dataspace space(H5Dget_space(dset));
    const int rank = H5Sget_simple_extent_ndims(space.get());
    if (rank < 0) fail(file, "cannot read the shape of " + name_of(dset));
    std::vector<hsize_t> dims(static_cast<size_t>(rank));
    H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr);
    return dims;
}

namespace {

void append_raw(hid_t dset, hid_t mtype, const void* data, hsize_t n_rows,
                const std::string& file) {
    if (n_rows == 0) return;
    std::vector<hsize_t> dims = shape(dset, file);
    const hsize_t first = dims[0];
    dims[0] += n_rows;
    if (H5Dset_extent(dset, dims.data()) < 0) fail(file, "cannot extend " + name_of(dset));
    auto [fspace, mspace] = select_rows(dset, first, n_rows, file);
    if (H5Dwrite(dset, mtype, mspace.get(), fspace.get(), H5P_DEFAULT, data) < 0)
        fail(file, "cannot write to " + name_of(dset) + " (disk full?)");
}

}  // namespace

void append_rows(hid_t dset, Type t, const void* data, hsize_t n_rows, const std::string& file) {
    append_raw(dset, mem_type(t), data, n_rows, file);
}

void append_string_row(hid_t dset, const std::string& s, const std::string& file) {
    Datatype ft(H5Dget_type(dset));
    const size_t width = H5Tget_size(ft.get());
    Datatype mt = fixed_string(width);
    std::vector<char> buf(width, '\0');
    std::memcpy(buf.data(), s.data(), std::min(width, s.size()));
    append_raw(dset, mt.get(), buf.data(), 1, file);
}

void set_rows(hid_t dset, hsize_t n_rows, const std::string& file) {
    std::vector<hsize_t> dims = shape(dset, file);
    dims[0] = n_rows;
    if (H5Dset_extent(dset, dims.data()) < 0) fail(file, "cannot resize " + name_of(dset));
}

template <class T>
std::vector<T> read_rows(hid_t dset, hsize_t first, hsize_t count, const std::string& file,
                         std::vector<hsize_t>* inner) {
    Datatype ft(H5Dget_type(dset));
    const H5T_class_t cls = H5Tget_class(ft.get());
    if (cls != H5T_INTEGER && cls != H5T_FLOAT)
        throw InputError(file + ": dataset " + name_of(dset) + " is not numeric");
    std::vector<hsize_t> dims = shape(dset, file);
    if (dims.empty()) throw InputError(file + ": dataset " + name_of(dset) + " is a scalar");
    std::vector<hsize_t> in(dims.begin() + 1, dims.end());
    if (inner) *inner = in;
    std::vector<T> out(static_cast<size_t>(count * product(in)));
    auto [fspace, mspace] = select_rows(dset, first, count, file);
    if (count > 0 && H5Dread(dset, mem_type(type_of<T>()), mspace.get(), fspace.get(),
                             H5P_DEFAULT, out.data()) < 0)
        fail(file, "cannot read " + name_of(dset) + " (corrupt file?)");
    return out;
}

template <class T>
std::vector<T> read_all(hid_t dset, const std::string& file, std::vector<hsize_t>* dims) {
    Datatype ft(H5Dget_type(dset));
    const H5T_class_t cls = H5Tget_class(ft.get());
    if (cls != H5T_INTEGER && cls != H5T_FLOAT)
        throw InputError(file + ": dataset " + name_of(dset) + " is not numeric");
    const std::vector<hsize_t> d = shape(dset, file);
    if (dims) *dims = d;
    std::vector<T> out(static_cast<size_t>(product(d)));
    if (!out.empty() &&
        H5Dread(dset, mem_type(type_of<T>()), H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()) < 0)
        fail(file, "cannot read " + name_of(dset) + " (corrupt file?)");
    return out;
}

std::vector<std::string> read_string_rows(hid_t dset, hsize_t first, hsize_t count,
                                          const std::string& file) {
    Datatype ft(H5Dget_type(dset));
    if (H5Tget_class(ft.get()) != H5T_STRING || H5Tis_variable_str(ft.get()) > 0)
        throw InputError(file + ": dataset " + name_of(dset) + " is not a fixed-length string");
    const size_t width = H5Tget_size(ft.get());
    Datatype mt = fixed_string(width);
    std::vector<char> buf(static_cast<size_t>(std::max<hsize_t>(count, 1)) * width, '\0');
    auto [fspace, mspace] = select_rows(dset, first, count, file);
    if (count > 0 && H5Dread(dset, mt.get(), mspace.get(), fspace.get(), H5P_DEFAULT,
                             buf.data()) < 0)
        fail(file, "cannot read " + name_of(dset));
    std::vector<std::string> out;
    for (hsize_t i = 0; i < count; ++i) {
        std::string s(buf.data() + i * width, width);
        s.erase(std::find(s.begin(), s.end(), '\0'), s.end());
        out.push_back(std::move(s));
    }
    return out;
}

template std::vector<double> read_rows<double>(hid_t, hsize_t, hsize_t, const std::string&,
                                               std::vector<hsize_t>*);
template std::vector<int> read_rows<int>(hid_t, hsize_t, hsize_t, const std::string&,
                                         std::vector<hsize_t>*);
template std::vector<std::int64_t> read_rows<std::int64_t>(hid_t, hsize_t, hsize_t,
                                                           const std::string&,
                                                           std::vector<hsize_t>*);
template std::vector<double> read_all<double>(hid_t, const std::string&, std::vector<hsize_t>*);
template std::vector<int> read_all<int>(hid_t, const std::string&, std::vector<hsize_t>*);
template std::vector<std::int64_t> read_all<std::int64_t>(hid_t, const std::string&,
                                                          std::vector<hsize_t>*);
template std::vector<std::uint64_t> read_all<std::uint64_t>(hid_t, const std::string&,
                                                            std::vector<hsize_t>*);

}  // namespace jam::io::h5
