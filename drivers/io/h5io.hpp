// crush: a small checked wrapper over the HDF5 C API for the driver layer (snapshots and
// checkpoints). Every call checks its status and throws std::runtime_error naming the file and
// dataset; files are created under a temporary name and renamed into place by commit(), so a
// crash mid-write never leaves a half file where a good one stood.
#pragma once
#include <hdf5.h>

#include <string>
#include <vector>

namespace crush {

class H5Out {
 public:
  explicit H5Out(std::string path);  // creates path.tmp
  ~H5Out();                          // an uncommitted file is removed
  H5Out(const H5Out&) = delete;
  H5Out& operator=(const H5Out&) = delete;
  void reals(const std::string& name, const double* data, size_t n0, size_t n1 = 0);
  void ints(const std::string& name, const int* data, size_t n0, size_t n1 = 0);
  void longs(const std::string& name, const long long* data, size_t n);
  void reals(const std::string& name, const std::vector<double>& v) { reals(name, v.data(), v.size()); }
  void ints(const std::string& name, const std::vector<int>& v) { ints(name, v.data(), v.size()); }
  void real(const std::string& name, double v) { reals(name, &v, 1); }
  void integer(const std::string& name, long long v) { longs(name, &v, 1); }
  void text(const std::string& name, const std::string& s);
  void group(const std::string& name);
  void commit();  // flush, fsync, close and rename into place

 private:
  void write(const std::string& name, hid_t type, const void* data, size_t n0, size_t n1);
  std::string path_, tmp_;
  hid_t file_ = -1;
  std::string sums_;  // "name type hash" per dataset, written as the dataset `checksums` by commit()
};

// FNV-1a 64 of a dataset's bytes (native layout), the checksum files carry per dataset.
unsigned long long h5_checksum(const void* data, size_t bytes);

class H5In {
 public:
  explicit H5In(std::string path);
  ~H5In();
  H5In(const H5In&) = delete;
  H5In& operator=(const H5In&) = delete;
  bool has(const std::string& name) const;
  std::vector<size_t> dims(const std::string& name) const;
  std::vector<double> reals(const std::string& name, size_t expect = size_t(-1)) const;
  std::vector<int> ints(const std::string& name, size_t expect = size_t(-1)) const;
  std::vector<long long> longs(const std::string& name, size_t expect = size_t(-1)) const;
  double real(const std::string& name) const { return reals(name, 1)[0]; }
  long long integer(const std::string& name) const { return longs(name, 1)[0]; }
  std::string text(const std::string& name) const;
  const std::string& path() const { return path_; }
  // Checksums: a file crush wrote has a `checksums` dataset; with it every read is verified (a
  // mismatch throws naming the dataset). verify_all() reads and checks every dataset it lists.
  bool has_checksums() const { return !sums_.empty(); }
  void verify(bool on) const { verify_ = on; }  // off: reads are not checked (identity fields read first)
  void verify_all() const;

 private:
  template <class T>
  std::vector<T> read(const std::string& name, hid_t type, size_t expect) const;
  std::string path_;
  hid_t file_ = -1;
  struct Sum { char type; unsigned long long hash; };
  std::vector<std::pair<std::string, Sum>> sums_;
  mutable bool verify_ = true;
  const Sum* sum_of(const std::string& name) const;
};

}  // namespace crush
