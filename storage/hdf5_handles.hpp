// RAII ownership of HDF5 C-API handles and the few typed read/write helpers the run and checkpoint
// files need. Internal to jam_io: public io headers do not include this (or hdf5.h).
//
// Error policy: HDF5's automatic error-stack printing is switched off (per thread: the Debian
// build is thread-safe, where the setting is thread-local), and every failing call becomes a
// jam::InputError "<file>: <what failed>" (HDF5's own stack text stays out of it).
#pragma once

#include <hdf5.h>

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace jam::io::h5 {

// Turns off HDF5's error printing for the calling thread. Cheap; every entry point calls it.
void quiet();

// The innermost message of the current HDF5 error stack ("" if none).
std::string error_detail();

// Throws InputError "file: what (detail)".
[[noreturn]] void fail(const std::string& file, const std::string& what);

// Owns one hid_t and closes it with Close. Move-only.
template <herr_t (*Close)(hid_t)>
class Handle {
public:
    Handle() = default;
    explicit Handle(hid_t id) : id_(id) {}
    Handle(Handle&& o) noexcept : id_(std::exchange(o.id_, H5I_INVALID_HID)) {}
    Handle& operator=(Handle&& o) noexcept {
        if (this != &o) {
            reset();
            id_ = std::exchange(o.id_, H5I_INVALID_HID);
        }
        return *this;
    }
    Handle(const Handle&) = delete;
    Handle& operator=(const Handle&) = delete;
    ~Handle() { reset(); }

    hid_t get() const { return id_; }
    bool valid() const { return id_ >= 0; }
    // Closes now; returns false if HDF5 reported a failure (e.g. a flush on close failed).
    bool reset() {
        bool ok = true;
        if (id_ >= 0) ok = Close(id_) >= 0;
        id_ = H5I_INVALID_HID;
        return ok;
    }

private:
    hid_t id_ = H5I_INVALID_HID;
};

using File = Handle<H5Fclose>;
using Group = Handle<H5Gclose>;
using Dataset = Handle<H5Dclose>;
using Dataspace = Handle<H5Sclose>;
using Attribute = Handle<H5Aclose>;
using PropList = Handle<H5Pclose>;
using Datatype = Handle<H5Tclose>;

// Element types stored on disk (little-endian, fixed width) and in memory.
enum class Type { F64, I32, I64, U64 };
hid_t file_type(Type t);
hid_t mem_type(Type t);
template <class T> constexpr Type type_of();
template <> constexpr Type type_of<double>() { return Type::F64; }
template <> constexpr Type type_of<int>() { return Type::I32; }
template <> constexpr Type type_of<std::int64_t>() { return Type::I64; }
template <> constexpr Type type_of<std::uint64_t>() { return Type::U64; }

// --- files --------------------------------------------------------------------------------------
// Creates `path`; refuses (InputError) if it exists unless overwrite.
File create_file(const std::string& path, bool overwrite);
// Opens an existing HDF5 file; clear errors for a missing, unreadable or non-HDF5 file.
File open_file(const std::string& path, bool writable);
void flush(hid_t file, const std::string& path);

// --- groups and links ---------------------------------------------------------------------------
// Whether the '/'-separated relative path exists below loc (every component checked in turn).
bool exists(hid_t loc, const std::string& rel_path);
Group create_group(hid_t loc, const std::string& name, const std::string& file);
Group open_group(hid_t loc, const std::string& name, const std::string& file);
// Names of the direct members of a group, in name order.
std::vector<std::string> list_members(hid_t group, const std::string& file);

// --- attributes ---------------------------------------------------------------------------------
void write_attr_ints(hid_t loc, const std::string& name, const std::vector<int>& v,
                     const std::string& file);
void write_attr_string(hid_t loc, const std::string& name, const std::string& v,
                       const std::string& file);
void write_attr_strings(hid_t loc, const std::string& name, const std::vector<std::string>& v,
                        const std::string& file);
bool has_attr(hid_t loc, const std::string& name);
std::vector<int> read_attr_ints(hid_t loc, const std::string& name, const std::string& file);
std::string read_attr_string(hid_t loc, const std::string& name, const std::string& file);

// --- scalar and fixed datasets ------------------------------------------------------------------
void write_string(hid_t loc, const std::string& name, const std::string& v, const std::string& file);
std::string read_string(hid_t loc, const std::string& name, const std::string& file);
// A list of strings as one 1-D fixed-length (null-padded) string dataset.
void write_strings(hid_t loc, const std::string& name, const std::vector<std::string>& v,
                   const std::string& file);
std::vector<std::string> read_strings(hid_t loc, const std::string& name, const std::string& file);
// A fixed-shape numeric dataset (dims may be {} for a scalar).
void write_array(hid_t loc, const std::string& name, Type t, const std::vector<hsize_t>& dims,
                 const void* data, const std::string& file);

// --- extendible datasets (first dimension grows: one row per frame or per contact) -------------
// Creates a chunked, deflate-compressed dataset of shape [0, inner...], max [unlimited, inner...].
Dataset create_rows(hid_t loc, const std::string& name, Type t, const std::vector<hsize_t>& inner,
                    hsize_t chunk_rows, int deflate, const std::string& file);
// Same for fixed-length strings of `width` bytes (null-padded, longer strings cut).
Dataset create_string_rows(hid_t loc, const std::string& name, size_t width, hsize_t chunk_rows,
                           int deflate, const std::string& file);
// write_through: open without a raw-data chunk cache (see write_through_access()).
Dataset open_dataset(hid_t loc, const std::string& name, const std::string& file,
                     bool write_through = false);
PropList write_through_access();
std::vector<hsize_t> shape(hid_t dset, const std::string& file);
// Appends n_rows rows (row-major, each of prod(inner) elements) at the end.
void append_rows(hid_t dset, Type t, const void* data, hsize_t n_rows, const std::string& file);
void append_string_row(hid_t dset, const std::string& s, const std::string& file);
// Resizes the first dimension (dropping rows past n_rows).
void set_rows(hid_t dset, hsize_t n_rows, const std::string& file);

// Reads rows [first, first + count) of a dataset; *inner receives the row shape.
template <class T>
std::vector<T> read_rows(hid_t dset, hsize_t first, hsize_t count, const std::string& file,
                         std::vector<hsize_t>* inner = nullptr);
std::vector<std::string> read_string_rows(hid_t dset, hsize_t first, hsize_t count,
                                          const std::string& file);
// Reads a whole dataset (any rank) of numbers, converting to T.
template <class T>
std::vector<T> read_all(hid_t dset, const std::string& file, std::vector<hsize_t>* dims = nullptr);

// Object name of an id ("/observables/energy/value"), for messages.
std::string name_of(hid_t id);

}  // namespace jam::io::h5
