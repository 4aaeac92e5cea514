#include "src/record/hdf5_record.h"

#include <hdf5.h>
#include <unistd.h>

#include <algorithm>
#include <stdexcept>

#include "src/core/files.h"

namespace swarmsense {

namespace {

constexpr hsize_t kChunkBytes = 1 << 18;  // ~256 kB chunks: compressed well, read fast

// Throws naming `path` when an HDF5 call failed (negative id or status).
hid_t Check(hid_t id, const std::string& what, const std::string& path) {
  if (id < 0) throw std::runtime_error(path + ": HDF5 could not " + what);
  return id;
}

// An HDF5 id closed at the end of its scope by `close`.
class Handle {
 public:
  Handle(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
  ~Handle() {
    if (id_ >= 0) close_(id_);
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  hid_t get() const { return id_; }

 private:
  hid_t id_;
  herr_t (*close_)(hid_t);
};

// Makes every group along `path` ("a/b/c": a and a/b) in `file`, without timestamps.
void MakeGroups(hid_t file, const std::string& path, const std::string& where) {
  for (size_t slash = path.find('/'); slash != std::string::npos;
       slash = path.find('/', slash + 1)) {
    const std::string group = path.substr(0, slash);
    if (H5Lexists(file, group.c_str(), H5P_DEFAULT) > 0) continue;
    Handle plist(H5Pcreate(H5P_GROUP_CREATE), H5Pclose);
    H5Pset_obj_track_times(plist.get(), false);
    Handle g(Check(H5Gcreate2(file, group.c_str(), H5P_DEFAULT, plist.get(), H5P_DEFAULT),
                   "create " + group, where),
             H5Gclose);
  }
}

// A scalar text attribute, variable-length UTF-8 (h5py reads it as str).
void TextAttribute(hid_t object, const std::string& name, const std::string& value,
                   const std::string& where) {
  Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(type.get(), H5T_VARIABLE);
  H5Tset_cset(type.get(), H5T_CSET_UTF8);
  Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  Handle a(
      Check(H5Acreate2(object, name.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT),
            "create attribute " + name, where),
      H5Aclose);
  const char* text = value.c_str();
  Check(H5Awrite(a.get(), type.get(), &text), "write attribute " + name, where);
}

// A scalar attribute stored as `file_type`, written from `value` in `memory_type`.
void ScalarAttribute(hid_t object, const std::string& name, hid_t file_type, hid_t memory_type,
                     const void* value, const std::string& where) {
  Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  Handle a(Check(H5Acreate2(object, name.c_str(), file_type, space.get(), H5P_DEFAULT, H5P_DEFAULT),
                 "create attribute " + name, where),
           H5Aclose);
  Check(H5Awrite(a.get(), memory_type, value), "write attribute " + name, where);
}

// A scalar integer attribute (int64).
void IntegerAttribute(hid_t object, const std::string& name, int64_t value,
                      const std::string& where) {
  ScalarAttribute(object, name, H5T_STD_I64LE, H5T_NATIVE_INT64, &value, where);
}

// A scalar number attribute.
void NumberAttribute(hid_t object, const std::string& name, double value,
                     const std::string& where) {
  ScalarAttribute(object, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &value, where);
}

// A 1-D attribute of variable-length texts (h5py reads it as an array of str).
void TextListAttribute(hid_t object, const std::string& name,
                       const std::vector<std::string>& values, const std::string& where) {
  Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(type.get(), H5T_VARIABLE);
  H5Tset_cset(type.get(), H5T_CSET_UTF8);
  const hsize_t n = values.size();
  Handle space(H5Screate_simple(1, &n, nullptr), H5Sclose);
  std::vector<const char*> pointers;
  for (const std::string& v : values) pointers.push_back(v.c_str());
  Handle a(
      Check(H5Acreate2(object, name.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT),
            "create attribute " + name, where),
      H5Aclose);
  Check(H5Awrite(a.get(), type.get(), pointers.data()), "write attribute " + name, where);
}

// One array as a dataset: chunked, shuffled and deflated; int32 or float64.
void WriteArray(hid_t file, const std::string& path, const RecordedArray& array,
                const std::string& where) {
  MakeGroups(file, path, where);
  std::vector<hsize_t> dims = {static_cast<hsize_t>(array.Rows())};
  for (int d : array.shape) dims.push_back(static_cast<hsize_t>(d));
  Handle space(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr), H5Sclose);
  // chunks of whole rows, about kChunkBytes each; no chunking for an empty array
  Handle plist(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
  H5Pset_obj_track_times(plist.get(), false);  // no timestamps: the same trial, the same bytes
  hsize_t row = 1;
  for (size_t i = 1; i < dims.size(); ++i) row *= dims[i];
  if (dims[0] > 0 && row > 0) {
    std::vector<hsize_t> chunk = dims;
    chunk[0] = std::clamp<hsize_t>(kChunkBytes / (8 * row), 1, dims[0]);
    H5Pset_chunk(plist.get(), static_cast<int>(chunk.size()), chunk.data());
    H5Pset_shuffle(plist.get());
    H5Pset_deflate(plist.get(), 4);
  }
  const hid_t stored = array.integer ? H5T_STD_I32LE : H5T_IEEE_F64LE;
  Handle set(Check(H5Dcreate2(file, path.c_str(), stored, space.get(), H5P_DEFAULT, plist.get(),
                              H5P_DEFAULT),
                   "create " + path, where),
             H5Dclose);
  if (!array.values.empty()) {
    if (array.integer) {
      std::vector<int> ints(array.values.begin(), array.values.end());
      Check(H5Dwrite(set.get(), H5T_NATIVE_INT, H5S_ALL, H5S_ALL, H5P_DEFAULT, ints.data()),
            "write " + path, where);
    } else {
      Check(H5Dwrite(set.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT,
                     array.values.data()),
            "write " + path, where);
    }
  }
  TextAttribute(set.get(), "description", array.description, where);
  if (!array.columns.empty()) TextListAttribute(set.get(), "columns", array.columns, where);
}

// The file's attributes: the trial's texts, numbers and integers, its seed, the layout's names
// and its drawn sensors.
void FileAttributes(hid_t file, const TrialRecording& recording, const std::string& path) {
  for (const auto& [name, value] : recording.text_attributes())
    TextAttribute(file, name, value, path);
  for (const auto& [name, value] : recording.number_attributes())
    NumberAttribute(file, name, value, path);
  for (const auto& [name, value] : recording.integer_attributes())
    IntegerAttribute(file, name, value, path);
  const uint64_t seed = recording.seed();
  Handle seed_space(H5Screate(H5S_SCALAR), H5Sclose);
  Handle seed_attribute(
      H5Acreate2(file, "seed", H5T_STD_U64LE, seed_space.get(), H5P_DEFAULT, H5P_DEFAULT),
      H5Aclose);
  Check(H5Awrite(Check(seed_attribute.get(), "create attribute seed", path), H5T_NATIVE_UINT64,
                 &seed),
        "write attribute seed", path);
  const TrialStateLayout& layout = recording.layout();
  TextListAttribute(file, "input_names", layout.input_names, path);
  TextListAttribute(file, "output_names", layout.output_names, path);
  TextListAttribute(file, "counter_names", layout.counter_names, path);
  // the drawn target sensors: axes in the robot frame
  Handle space(
      H5Screate_simple(1, std::vector<hsize_t>{layout.sector_directions.size()}.data(), nullptr),
      H5Sclose);
  Handle sectors(
      H5Acreate2(file, "sector_directions", H5T_IEEE_F64LE, space.get(), H5P_DEFAULT, H5P_DEFAULT),
      H5Aclose);
  if (!layout.sector_directions.empty())
    H5Awrite(sectors.get(), H5T_NATIVE_DOUBLE, layout.sector_directions.data());
  NumberAttribute(file, "sector_range", layout.sector_range, path);
  NumberAttribute(file, "sector_opening", layout.sector_opening, path);
}

// The file's bytes, built in memory (HDF5's core driver, no backing store): a full disk can
// then only fail our own write, with the system's reason, and HDF5 never holds a file it
// could not flush (whose clean-up at exit crashed).
std::string Hdf5Image(const TrialRecording& recording, const std::string& path) {
  Handle access(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
  Check(H5Pset_fapl_core(access.get(), 1 << 20, false), "keep the file in memory", path);
  Handle file(Check(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, access.get()),
                    "create the file", path),
              H5Fclose);
  FileAttributes(file.get(), recording, path);
  for (const auto& [name, array] : recording.arrays()) WriteArray(file.get(), name, array, path);
  // the image: its size, then its bytes
  Check(H5Fflush(file.get(), H5F_SCOPE_GLOBAL), "flush the file", path);
  const ssize_t size = H5Fget_file_image(file.get(), nullptr, 0);
  if (size < 0) Check(-1, "build the file", path);
  std::string image(static_cast<size_t>(size), '\0');
  if (H5Fget_file_image(file.get(), image.data(), image.size()) != size)
    Check(-1, "build the file", path);
  return image;
}

}  // namespace

void WriteHdf5Record(const TrialRecording& recording, const std::string& path) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // errors come back as ids < 0, not as prints
  const std::string image = Hdf5Image(recording, path);
  // what a recording killed mid-way left: FILE.part-PID (FILE.tmp, which WriteFileAtomically
  // leaves when killed, is overwritten)
  RemoveStalePartialFiles(path);
  WriteFileAtomically(path, image);
}

}  // namespace swarmsense
