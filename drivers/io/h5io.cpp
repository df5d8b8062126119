#include "io/h5io.hpp"

#include "io/io_error.hpp"

#include <cstdlib>
#include <cstring>

#include <fcntl.h>
#include <unistd.h>

#include <cstdio>
#include <stdexcept>

namespace crush {

namespace {
struct Quiet {  // HDF5 prints its own error stack by default; we report errors ourselves
  // and no exit handler: after a write that failed on a full disk, HDF5 1.10's own handler retries
  // closing the broken file at exit and crashes (the OS frees what is left)
  Quiet() {
    H5dont_atexit();
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  }
};
const Quiet quiet_hdf5;
}  // namespace

H5Out::H5Out(std::string path) : path_(std::move(path)), tmp_(path_ + ".tmp") {
  errno = 0;
  file_ = H5Fcreate(tmp_.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (file_ < 0) throw output_error("cannot create", tmp_, errno);
}

H5Out::~H5Out() {
  if (file_ >= 0) {
    H5Fclose(file_);
    std::remove(tmp_.c_str());
  }
}

unsigned long long h5_checksum(const void* data, size_t bytes) {
  unsigned long long h = 1469598103934665603ull;
  const unsigned char* p = static_cast<const unsigned char*>(data);
  for (size_t i = 0; i < bytes; ++i) h = (h ^ p[i]) * 1099511628211ull;
  return h;
}

namespace {
char type_code(hid_t t) {
  if (H5Tequal(t, H5T_NATIVE_DOUBLE) > 0) return 'd';
  if (H5Tequal(t, H5T_NATIVE_INT) > 0) return 'i';
  if (H5Tequal(t, H5T_NATIVE_LLONG) > 0) return 'l';
  return 'c';
}
size_t type_size(char c) { return c == 'd' ? sizeof(double) : c == 'i' ? sizeof(int) : c == 'l' ? sizeof(long long) : 1; }
}  // namespace

void H5Out::write(const std::string& name, hid_t type, const void* data, size_t n0, size_t n1) {
  hsize_t dims[2] = {n0, n1};
  const hid_t space = H5Screate_simple(n1 ? 2 : 1, dims, nullptr);
  const hid_t ds = H5Dcreate2(file_, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  herr_t st = -1;
  if (ds >= 0) st = (n0 == 0) ? 0 : H5Dwrite(ds, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data);
  if (ds >= 0) H5Dclose(ds);
  H5Sclose(space);
  if (ds < 0 || st < 0) throw output_error("cannot write dataset '" + name + "' to", tmp_, errno);
  const char c = type_code(type);
  char b[64];
  std::snprintf(b, sizeof b, " %c %016llx\n", c, h5_checksum(data, n0 * (n1 ? n1 : 1) * type_size(c)));
  sums_ += name + b;
}

void H5Out::reals(const std::string& name, const double* d, size_t n0, size_t n1) {
  write(name, H5T_NATIVE_DOUBLE, d, n0, n1);
}
void H5Out::ints(const std::string& name, const int* d, size_t n0, size_t n1) { write(name, H5T_NATIVE_INT, d, n0, n1); }
void H5Out::longs(const std::string& name, const long long* d, size_t n) { write(name, H5T_NATIVE_LLONG, d, n, 0); }
void H5Out::text(const std::string& name, const std::string& s) { write(name, H5T_NATIVE_CHAR, s.data(), s.size(), 0); }

void H5Out::group(const std::string& name) {
  const hid_t g = H5Gcreate2(file_, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  if (g < 0) throw output_error("cannot create group '" + name + "' in", tmp_, errno);
  H5Gclose(g);
}

void H5Out::commit() {
  {
    const std::string sums = sums_;  // not itself listed
    hsize_t n = sums.size();
    const hid_t space = H5Screate_simple(1, &n, nullptr);
    const hid_t ds = H5Dcreate2(file_, "checksums", H5T_NATIVE_CHAR, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    const herr_t st = ds >= 0 && n > 0 ? H5Dwrite(ds, H5T_NATIVE_CHAR, H5S_ALL, H5S_ALL, H5P_DEFAULT, sums.data()) : (ds >= 0 ? 0 : -1);
    if (ds >= 0) H5Dclose(ds);
    H5Sclose(space);
    if (st < 0) throw output_error("cannot write the checksums to", tmp_, errno);
  }
  errno = 0;
  const bool flushed = H5Fflush(file_, H5F_SCOPE_GLOBAL) >= 0;
  const int err = errno;
  // closed even when the flush failed (a full disk): an id left open makes HDF5's own exit handler
  // retry the write and crash
  const bool ok = H5Fclose(file_) >= 0 && flushed;
  file_ = -1;
  if (!ok) {
    std::remove(tmp_.c_str());
    throw output_error("cannot finish", tmp_, err);
  }
  const int fd = ::open(tmp_.c_str(), O_RDONLY);  // the data must be on disk before the rename
  if (fd >= 0) {
    ::fsync(fd);
    ::close(fd);
  }
  if (std::rename(tmp_.c_str(), path_.c_str()) != 0) {
    const int err = errno;
    std::remove(tmp_.c_str());
    throw output_error("cannot rename to " + path_ + ":", tmp_, err);
  }
}

H5In::H5In(std::string path) : path_(std::move(path)) {
  file_ = H5Fopen(path_.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (file_ >= 0 && has("checksums")) {
    const auto d = dims("checksums");
    std::string t(d.empty() ? 0 : d[0], '\0');
    if (!t.empty()) {
      const hid_t ds = H5Dopen2(file_, "checksums", H5P_DEFAULT);
      const herr_t st = ds >= 0 ? H5Dread(ds, H5T_NATIVE_CHAR, H5S_ALL, H5S_ALL, H5P_DEFAULT, &t[0]) : -1;
      if (ds >= 0) H5Dclose(ds);
      if (st < 0) throw std::runtime_error(path_ + ": cannot read its checksums");
    }
    size_t a = 0;
    while (a < t.size()) {
      const size_t e = t.find('\n', a);
      const std::string line = t.substr(a, e == std::string::npos ? std::string::npos : e - a);
      a = e == std::string::npos ? t.size() : e + 1;
      const size_t s2 = line.rfind(' '), s1 = s2 == std::string::npos || s2 == 0 ? std::string::npos : line.rfind(' ', s2 - 1);
      if (s1 == std::string::npos || s2 != s1 + 2) throw std::runtime_error(path_ + ": malformed checksum list");
      sums_.push_back({line.substr(0, s1), Sum{line[s1 + 1], std::strtoull(line.c_str() + s2 + 1, nullptr, 16)}});
    }
    if (sums_.empty()) sums_.push_back({"", Sum{'c', 0}});  // a file with no datasets still "has" checksums
  }
  if (file_ < 0) throw std::runtime_error(path_ + ": cannot open as an HDF5 file");
}
H5In::~H5In() {
  if (file_ >= 0) H5Fclose(file_);
}

bool H5In::has(const std::string& name) const {
  // check each path component, since H5Lexists fails on a missing parent
  size_t pos = 0;
  while (true) {
    const size_t slash = name.find('/', pos + 1);
    const std::string part = name.substr(0, slash);
    if (!part.empty() && part != "/" && H5Lexists(file_, part.c_str(), H5P_DEFAULT) <= 0) return false;
    if (slash == std::string::npos) return true;
    pos = slash;
  }
}

std::vector<size_t> H5In::dims(const std::string& name) const {
  if (!has(name)) throw std::runtime_error(path_ + ": dataset '" + name + "' is missing");
  const hid_t ds = H5Dopen2(file_, name.c_str(), H5P_DEFAULT);
  if (ds < 0) throw std::runtime_error(path_ + ": cannot open dataset '" + name + "'");
  const hid_t sp = H5Dget_space(ds);
  hsize_t d[8] = {0};
  const int nd = H5Sget_simple_extent_dims(sp, d, nullptr);
  H5Sclose(sp);
  H5Dclose(ds);
  if (nd < 0 || nd > 8) throw std::runtime_error(path_ + ": bad dataspace for '" + name + "'");
  return std::vector<size_t>(d, d + nd);
}

template <class T>
std::vector<T> H5In::read(const std::string& name, hid_t type, size_t expect) const {
  const auto d = dims(name);
  size_t n = 1;
  for (size_t x : d) n *= x;
  if (expect != size_t(-1) && n != expect)
    throw std::runtime_error(path_ + ": dataset '" + name + "' has " + std::to_string(n) + " values, expected " +
                             std::to_string(expect));
  std::vector<T> v(n);
  if (n == 0) return v;
  const hid_t ds = H5Dopen2(file_, name.c_str(), H5P_DEFAULT);
  const herr_t st = ds >= 0 ? H5Dread(ds, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) : -1;
  if (ds >= 0) H5Dclose(ds);
  if (st < 0) throw std::runtime_error(path_ + ": cannot read dataset '" + name + "'");
  if (!sums_.empty() && verify_) {
    const Sum* c = sum_of(name);
    if (!c) throw std::runtime_error(path_ + ": dataset '" + name + "' has no checksum (the file was altered)");
    if (h5_checksum(v.data(), n * sizeof(T)) != c->hash || type_size(c->type) != sizeof(T))
      throw std::runtime_error(path_ + ": dataset '" + name + "' fails its checksum (the file is corrupt)");
  }
  return v;
}

const H5In::Sum* H5In::sum_of(const std::string& name) const {
  for (const auto& [n, s] : sums_)
    if (n == name) return &s;
  return nullptr;
}

void H5In::verify_all() const {
  verify_ = true;
  for (const auto& [n, s] : sums_) {
    if (n.empty()) continue;
    switch (s.type) {
      case 'd': read<double>(n, H5T_NATIVE_DOUBLE, size_t(-1)); break;
      case 'i': read<int>(n, H5T_NATIVE_INT, size_t(-1)); break;
      case 'l': read<long long>(n, H5T_NATIVE_LLONG, size_t(-1)); break;
      default: read<char>(n, H5T_NATIVE_CHAR, size_t(-1)); break;
    }
  }
}

std::vector<double> H5In::reals(const std::string& name, size_t e) const { return read<double>(name, H5T_NATIVE_DOUBLE, e); }
std::vector<int> H5In::ints(const std::string& name, size_t e) const { return read<int>(name, H5T_NATIVE_INT, e); }
std::vector<long long> H5In::longs(const std::string& name, size_t e) const {
  return read<long long>(name, H5T_NATIVE_LLONG, e);
}
std::string H5In::text(const std::string& name) const {
  const auto v = read<char>(name, H5T_NATIVE_CHAR, size_t(-1));
  return std::string(v.begin(), v.end());
}

}  // namespace crush
