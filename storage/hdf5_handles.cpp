#include "storage/hdf5_handles.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "engine/errors.hpp"

namespace jam::io::h5 {

namespace fs = std::filesystem;

void quiet() {
    // Error stacks and their auto-print settings are per thread in a thread-safe HDF5 build.
    thread_local bool done = false;
    if (!done) {
        H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
        done = true;
    }
}

namespace {

herr_t innermost(unsigned n, const H5E_error2_t* err, void* out) {
    // Walked upward: entry 0 is the most specific error.
    if (n == 0 && err->desc) *static_cast<std::string*>(out) = err->desc;
    return 0;
}

}  // namespace

std::string error_detail() {
    std::string out;
    H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, innermost, &out);
    return out;
}

void fail(const std::string& file, const std::string& what) {
    // The message says what failed in the reader's terms; HDF5's own innermost text ("truncated
    // file: eof = 3000, sblock->base_addr = 0, ...") is kept out of it (open_file reads it to
    // choose the message).
    H5Eclear2(H5E_DEFAULT);
    throw InputError(file + ": " + what);
}

hid_t file_type(Type t) {
    switch (t) {
        case Type::F64: return H5T_IEEE_F64LE;
        case Type::I32: return H5T_STD_I32LE;
        case Type::I64: return H5T_STD_I64LE;
        case Type::U64: return H5T_STD_U64LE;
    }
    return H5T_IEEE_F64LE;
}

hid_t mem_type(Type t) {
    switch (t) {
        case Type::F64: return H5T_NATIVE_DOUBLE;
        case Type::I32: return H5T_NATIVE_INT32;
        case Type::I64: return H5T_NATIVE_INT64;
        case Type::U64: return H5T_NATIVE_UINT64;
    }
    return H5T_NATIVE_DOUBLE;
}

std::string name_of(hid_t id) {
    char buf[512] = {0};
    const ssize_t n = H5Iget_name(id, buf, sizeof buf);
    return n > 0 ? std::string(buf) : std::string("?");
}

// --- files --------------------------------------------------------------------------------------

File create_file(const std::string& path, bool overwrite) {
    quiet();
    std::error_code ec;
    if (!overwrite && fs::exists(path, ec))
        throw InputError(path + ": file exists (refusing to overwrite it; pass overwrite to "
                                "replace it)");
    const fs::path parent = fs::path(path).parent_path();
    if (!parent.empty() && !fs::is_directory(parent, ec))
        throw InputError(path + ": cannot create file: directory " + parent.string() +
                         " does not exist");
    // H5F_ACC_EXCL makes the "refuse if it exists" check atomic against a racing writer.
    const hid_t id = H5Fcreate(path.c_str(), overwrite ? H5F_ACC_TRUNC : H5F_ACC_EXCL,
                               H5P_DEFAULT, H5P_DEFAULT);
    if (id < 0) {
        const int err = errno;
        fail(path, std::string("cannot create file") +
                       (err ? std::string(": ") + std::strerror(err) : std::string()));
    }
    return File(id);
}

File open_file(const std::string& path, bool writable) {
    quiet();
    std::error_code ec;
    if (!fs::exists(path, ec)) throw InputError(path + ": no such file");
    if (fs::is_directory(path, ec)) throw InputError(path + ": is a directory, not a file");
    {
        std::ifstream probe(path, std::ios::binary);
        if (!probe) throw InputError(path + ": cannot open file for reading");
    }
    const htri_t is = H5Fis_hdf5(path.c_str());
    if (is == 0) throw InputError(path + ": not an HDF5 file (no HDF5 signature found)");
    if (is < 0) fail(path, "cannot read the file header (truncated or corrupt?)");
    const hid_t id = H5Fopen(path.c_str(), writable ? H5F_ACC_RDWR : H5F_ACC_RDONLY, H5P_DEFAULT);
    if (id < 0) {
        const std::string detail = error_detail();
        if (detail.find("already open") != std::string::npos)
            fail(path, "cannot open: the file is already open in this process in another mode "
                       "(close its readers/writers first)");
        if (detail.find("truncated file") != std::string::npos)
            fail(path, "file is truncated (an incomplete copy, or written past a full disk)");
        fail(path, "cannot open HDF5 file (corrupt?)");
    }
    return File(id);
}

void flush(hid_t file, const std::string& path) {
    if (H5Fflush(file, H5F_SCOPE_LOCAL) < 0) fail(path, "cannot flush file (disk full?)");
}

// --- groups -------------------------------------------------------------------------------------

bool exists(hid_t loc, const std::string& rel_path) {
    quiet();
    std::string prefix;
    size_t start = 0;
    while (start <= rel_path.size()) {
        size_t slash = rel_path.find('/', start);
        if (slash == std::string::npos) slash = rel_path.size();
        const std::string part = rel_path.substr(start, slash - start);
        if (!part.empty()) {
            prefix += (prefix.empty() ? "" : "/") + part;
            if (H5Lexists(loc, prefix.c_str(), H5P_DEFAULT) <= 0) return false;
        }
        start = slash + 1;
    }
    return true;
}

Group create_group(hid_t loc, const std::string& name, const std::string& file) {
    const hid_t id = H5Gcreate2(loc, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    if (id < 0) fail(file, "cannot create group " + name);
    return Group(id);
}

Group open_group(hid_t loc, const std::string& name, const std::string& file) {
    if (!exists(loc, name)) throw InputError(file + ": missing group " + name);
    const hid_t id = H5Gopen2(loc, name.c_str(), H5P_DEFAULT);
    if (id < 0) fail(file, "cannot open group " + name);
    return Group(id);
}

namespace {

// 1.12 renamed the link-iteration API; 1.10 (Debian 12) only has the first version.
#if H5_VERSION_GE(1, 12, 0)
using LinkInfo = H5L_info2_t;
#define JAM_H5LITERATE H5Literate2
#else
using LinkInfo = H5L_info_t;
#define JAM_H5LITERATE H5Literate
#endif

herr_t collect_name(hid_t, const char* name, const LinkInfo*, void* out) {
    static_cast<std::vector<std::string>*>(out)->emplace_back(name);
    return 0;
}

}  // namespace

std::vector<std::string> list_members(hid_t group, const std::string& file) {
    std::vector<std::string> names;
    hsize_t idx = 0;
    if (JAM_H5LITERATE(group, H5_INDEX_NAME, H5_ITER_INC, &idx, collect_name, &names) < 0)
        fail(file, "cannot list group " + name_of(group));
    return names;
}

// --- attributes ---------------------------------------------------------------------------------

namespace {

Datatype string_type(size_t width) {
    Datatype t(H5Tcopy(H5T_C_S1));
    H5Tset_size(t.get(), std::max<size_t>(width, 1));
    H5Tset_strpad(t.get(), H5T_STR_NULLPAD);
    H5Tset_cset(t.get(), H5T_CSET_UTF8);
    return t;
}

Dataspace simple_space(const std::vector<hsize_t>& dims) {
    if (dims.empty()) return Dataspace(H5Screate(H5S_SCALAR));
    return Dataspace(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr));
}

void write_attr(hid_t loc, const std::string& name, hid_t ftype, hid_t mtype,
                const std::vector<hsize_t>& dims, const void* data, const std::string& file) {
    if (H5Aexists(loc, name.c_str()) > 0) {
        // Rewrite in place when the shape and type match (the per-frame commit counter), so
        // frequent updates do not churn the object header.
        Attribute old(H5Aopen(loc, name.c_str(), H5P_DEFAULT));
        Dataspace osp(H5Aget_space(old.get()));
        Datatype oty(H5Aget_type(old.get()));
        hsize_t want = 1;
        for (hsize_t d : dims) want *= d;
        if (H5Sget_simple_extent_npoints(osp.get()) == static_cast<hssize_t>(want) &&
            H5Tequal(oty.get(), ftype) > 0) {
            if (H5Awrite(old.get(), mtype, data) < 0)
                fail(file, "cannot write attribute " + name + " of " + name_of(loc));
            return;
        }
        old.reset();
        H5Adelete(loc, name.c_str());
    }
    Dataspace space = simple_space(dims);
    Attribute a(H5Acreate2(loc, name.c_str(), ftype, space.get(), H5P_DEFAULT, H5P_DEFAULT));
    if (!a.valid() || H5Awrite(a.get(), mtype, data) < 0)
        fail(file, "cannot write attribute " + name + " of " + name_of(loc));
}

// Packs strings into one null-padded buffer of fixed width.
std::vector<char> pack(const std::vector<std::string>& v, size_t width) {
    std::vector<char> buf(std::max<size_t>(v.size(), 1) * width, '\0');
    for (size_t i = 0; i < v.size(); ++i)
        std::memcpy(buf.data() + i * width, v[i].data(), std::min(width, v[i].size()));
    return buf;
}

size_t max_width(const std::vector<std::string>& v) {
    size_t w = 1;
    for (const auto& s : v) w = std::max(w, s.size());
    return w;
}

// Reads every element of a string-typed attribute or dataset, fixed or variable length.
std::vector<std::string> read_string_object(hid_t obj, bool is_attr, const std::string& what,
                                            const std::string& file) {
    Datatype ftype(is_attr ? H5Aget_type(obj) : H5Dget_type(obj));
    if (!ftype.valid() || H5Tget_class(ftype.get()) != H5T_STRING)
        throw InputError(file + ": " + what + " is not a string");
    Dataspace space(is_attr ? H5Aget_space(obj) : H5Dget_space(obj));
    const hssize_t n = H5Sget_simple_extent_npoints(space.get());
    if (n < 0) fail(file, "cannot read the shape of " + what);
    std::vector<std::string> out;
    if (H5Tis_variable_str(ftype.get()) > 0) {
        Datatype mtype(H5Tcopy(H5T_C_S1));
        H5Tset_size(mtype.get(), H5T_VARIABLE);
        std::vector<char*> ptrs(static_cast<size_t>(n), nullptr);
        const herr_t rc = is_attr ? H5Aread(obj, mtype.get(), ptrs.data())
                                  : H5Dread(obj, mtype.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT,
                                            ptrs.data());
        if (rc < 0) fail(file, "cannot read " + what);
        for (char* p : ptrs) out.emplace_back(p ? p : "");
        H5Dvlen_reclaim(mtype.get(), space.get(), H5P_DEFAULT, ptrs.data());
        return out;
    }
    const size_t width = H5Tget_size(ftype.get());
    Datatype mtype = string_type(width);
    std::vector<char> buf(static_cast<size_t>(std::max<hssize_t>(n, 1)) * width, '\0');
    const herr_t rc = is_attr ? H5Aread(obj, mtype.get(), buf.data())
                              : H5Dread(obj, mtype.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT,
                                        buf.data());
    if (rc < 0) fail(file, "cannot read " + what);
    for (hssize_t i = 0; i < n; ++i) {
        std::string s(buf.data() + i * width, width);
        s.erase(std::find(s.begin(), s.end(), '\0'), s.end());
        out.push_back(std::move(s));
    }
    return out;
}

}  // namespace

void write_attr_ints(hid_t loc, const std::string& name, const std::vector<int>& v,
                     const std::string& file) {
    write_attr(loc, name, H5T_STD_I32LE, H5T_NATIVE_INT,
               v.size() == 1 ? std::vector<hsize_t>{} : std::vector<hsize_t>{v.size()}, v.data(),
               file);
}

void write_attr_string(hid_t loc, const std::string& name, const std::string& v,
                       const std::string& file) {
    Datatype t = string_type(v.size());
    const auto buf = pack({v}, std::max<size_t>(v.size(), 1));
    write_attr(loc, name, t.get(), t.get(), {}, buf.data(), file);
}

void write_attr_strings(hid_t loc, const std::string& name, const std::vector<std::string>& v,
                        const std::string& file) {
    const size_t w = max_width(v);
    Datatype t = string_type(w);
    const auto buf = pack(v, w);
    write_attr(loc, name, t.get(), t.get(), {v.size()}, buf.data(), file);
}

bool has_attr(hid_t loc, const std::string& name) { return H5Aexists(loc, name.c_str()) > 0; }

std::vector<int> read_attr_ints(hid_t loc, const std::string& name, const std::string& file) {
    const std::string what = "attribute " + name + " of " + name_of(loc);
    if (!has_attr(loc, name)) throw InputError(file + ": missing " + what);
    Attribute a(H5Aopen(loc, name.c_str(), H5P_DEFAULT));
    Datatype t(H5Aget_type(a.get()));
    if (!a.valid() || H5Tget_class(t.get()) != H5T_INTEGER)
        throw InputError(file + ": " + what + " is not an integer");
    Dataspace space(H5Aget_space(a.get()));
    const hssize_t n = H5Sget_simple_extent_npoints(space.get());
    std::vector<int> v(static_cast<size_t>(std::max<hssize_t>(n, 0)));
    if (n < 0 || H5Aread(a.get(), H5T_NATIVE_INT, v.data()) < 0) fail(file, "cannot read " + what);
    return v;
}

std::string read_attr_string(hid_t loc, const std::string& name, const std::string& file) {
    const std::string what = "attribute " + name + " of " + name_of(loc);
    if (!has_attr(loc, name)) throw InputError(file + ": missing " + what);
    Attribute a(H5Aopen(loc, name.c_str(), H5P_DEFAULT));
    if (!a.valid()) fail(file, "cannot open " + what);
    auto v = read_string_object(a.get(), true, what, file);
    return v.empty() ? std::string() : v[0];
}

// --- fixed datasets -----------------------------------------------------------------------------

void write_array(hid_t loc, const std::string& name, Type t, const std::vector<hsize_t>& dims,
                 const void* data, const std::string& file) {
    Dataspace space = simple_space(dims);
    Dataset d(H5Dcreate2(loc, name.c_str(), file_type(t), space.get(), H5P_DEFAULT, H5P_DEFAULT,
                         H5P_DEFAULT));
    if (!d.valid() || H5Dwrite(d.get(), mem_type(t), H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0)
        fail(file, "cannot write dataset " + name + " in " + name_of(loc));
}

void write_string(hid_t loc, const std::string& name, const std::string& v,
                  const std::string& file) {
    Datatype t = string_type(v.size());
    const auto buf = pack({v}, std::max<size_t>(v.size(), 1));
    Dataspace space(H5Screate(H5S_SCALAR));
    Dataset d(H5Dcreate2(loc, name.c_str(), t.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT,
                         H5P_DEFAULT));
    if (!d.valid() || H5Dwrite(d.get(), t.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, buf.data()) < 0)
        fail(file, "cannot write dataset " + name + " in " + name_of(loc));
}

std::string read_string(hid_t loc, const std::string& name, const std::string& file) {
    Dataset d = open_dataset(loc, name, file);
    auto v = read_string_object(d.get(), false, "dataset " + name_of(d.get()), file);
    return v.empty() ? std::string() : v[0];
}

void write_strings(hid_t loc, const std::string& name, const std::vector<std::string>& v,
                   const std::string& file) {
    const size_t w = max_width(v);
    Datatype t = string_type(w);
    const auto buf = pack(v, w);
    const hsize_t n = v.size();
    Dataspace space(H5Screate_simple(1, &n, nullptr));
    Dataset d(H5Dcreate2(loc, name.c_str(), t.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT,
                         H5P_DEFAULT));
    if (!d.valid() ||
        (n > 0 && H5Dwrite(d.get(), t.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, buf.data()) < 0))
        fail(file, "cannot write dataset " + name + " in " + name_of(loc));
}

std::vector<std::string> read_strings(hid_t loc, const std::string& name,
                                      const std::string& file) {
    Dataset d = open_dataset(loc, name, file);
    return read_string_object(d.get(), false, "dataset " + name_of(d.get()), file);
}

}  // namespace jam::io::h5
