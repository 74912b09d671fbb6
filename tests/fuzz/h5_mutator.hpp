// A structure-aware libFuzzer mutator for HDF5 inputs (issue #38): half of the
// mutations are libFuzzer's own on the bytes; the other half open the input as an HDF5
// file image in memory (the core driver), pick one numeric dataset or attribute and set
// one of its elements to a value that breaks assumptions (0, -1, NaN, inf, 2^31, 1e300,
// a bit flip of it) or, for an extendible dataset, change its length, then hand back the
// file's new image. Byte mutations alone rarely get past HDF5's own checksums and
// structure, so the readers' checks would go untested without these.
#pragma once
#include <hdf5.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#include <sanitizer/common_interface_defs.h>
#endif
#endif

extern "C" std::size_t LLVMFuzzerMutate(std::uint8_t* data, std::size_t size, std::size_t max_size);

namespace bpm_fuzz {

struct H5Target {
  std::string path;  // a dataset, or object path + "@" + attribute
  bool attribute = false;
};

inline herr_t collect_attribute(hid_t loc, const char* name, const H5A_info_t*, void* op) {
  auto* out = static_cast<std::pair<std::string, std::vector<H5Target>*>*>(op);
  hid_t a = H5Aopen(loc, name, H5P_DEFAULT);
  if (a >= 0) {
    hid_t t = H5Aget_type(a);
    const H5T_class_t c = H5Tget_class(t);
    if (c == H5T_INTEGER || c == H5T_FLOAT) out->second->push_back({out->first + "@" + name, true});
    H5Tclose(t);
    H5Aclose(a);
  }
  return 0;
}

inline herr_t collect_object(hid_t root, const char* name, const H5O_info_t* info, void* op) {
  auto* targets = static_cast<std::vector<H5Target>*>(op);
  std::pair<std::string, std::vector<H5Target>*> ctx{name, targets};
  hid_t o = H5Oopen(root, name, H5P_DEFAULT);
  if (o < 0) return 0;
  H5Aiterate2(o, H5_INDEX_NAME, H5_ITER_NATIVE, nullptr, collect_attribute, &ctx);
  if (info->type == H5O_TYPE_DATASET) {
    hid_t t = H5Dget_type(o);
    const H5T_class_t c = H5Tget_class(t);
    if (c == H5T_INTEGER || c == H5T_FLOAT) targets->push_back({name, false});
    H5Tclose(t);
  }
  H5Oclose(o);
  return 0;
}

inline double nasty_value(std::minstd_rand& rng, double old) {
  const double values[] = {0, -1, 1, 2, 9, 77, -5, 1e9, 2147483648.0, -2147483649.0, 1e300, -1e300,
                           std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
                           -std::numeric_limits<double>::infinity(), 0.5, 1.5, 1e-300};
  const std::size_t k = rng() % (sizeof values / sizeof values[0] + 2);
  if (k < sizeof values / sizeof values[0]) return values[k];
  if (k == sizeof values / sizeof values[0]) return -old;
  std::uint64_t bits;
  std::memcpy(&bits, &old, 8);
  bits ^= std::uint64_t{1} << (rng() % 64);
  std::memcpy(&old, &bits, 8);
  return old;
}

// Sets element `k` of a numeric dataset or attribute (read and written as double or
// int64, HDF5 converting to the stored type; a value out of that type's range saturates).
inline void poke(hid_t file, const H5Target& t, std::minstd_rand& rng) {
  if (t.attribute) {
    const std::size_t at = t.path.find('@');
    hid_t a = H5Aopen_by_name(file, t.path.substr(0, at).c_str(), t.path.substr(at + 1).c_str(), H5P_DEFAULT, H5P_DEFAULT);
    if (a < 0) return;
    hid_t s = H5Aget_space(a);
    const hssize_t n = H5Sget_simple_extent_npoints(s);
    if (n == 1) {
      double v = 0;
      H5Aread(a, H5T_NATIVE_DOUBLE, &v);
      v = nasty_value(rng, v);
      H5Awrite(a, H5T_NATIVE_DOUBLE, &v);
    }
    H5Sclose(s);
    H5Aclose(a);
    return;
  }
  hid_t d = H5Dopen2(file, t.path.c_str(), H5P_DEFAULT);
  if (d < 0) return;
  hid_t s = H5Dget_space(d);
  hsize_t n = 0;
  if (H5Sget_simple_extent_ndims(s) == 1) H5Sget_simple_extent_dims(s, &n, nullptr);
  hid_t dcpl = H5Dget_create_plist(d);
  const bool chunked = H5Pget_layout(dcpl) == H5D_CHUNKED;
  H5Pclose(dcpl);
  if (chunked && rng() % 4 == 0) {  // another length: shorter, longer or empty
    hsize_t len[1] = {rng() % 3 == 0 ? 0 : rng() % 2 ? n / 2 : n + 1 + rng() % 8};
    H5Dset_extent(d, len);
  } else if (n > 0 && n < (hsize_t{1} << 24)) {
    std::vector<double> v(n);
    if (H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) >= 0) {
      const std::size_t k = rng() % n;
      v[k] = nasty_value(rng, v[k]);
      H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
    }
  }
  H5Sclose(s);
  H5Dclose(d);
}

// The mutated image in data (its new size), or 0 when the input is not an HDF5 file.
inline std::size_t mutate_h5(std::uint8_t* data, std::size_t size, std::size_t max_size, unsigned seed) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  std::minstd_rand rng(seed);
  hid_t fapl = H5Pcreate(H5P_FILE_ACCESS);
  H5Pset_fapl_core(fapl, 64 * 1024, 0);
  if (H5Pset_file_image(fapl, data, size) < 0) {
    H5Pclose(fapl);
    return 0;
  }
  hid_t f = H5Fopen("fuzz-image.h5", H5F_ACC_RDWR, fapl);
  H5Pclose(fapl);
  if (f < 0) return 0;
  std::vector<H5Target> targets;
  H5Ovisit2(f, H5_INDEX_NAME, H5_ITER_NATIVE, collect_object, &targets, H5O_INFO_BASIC);
  const int edits = 1 + static_cast<int>(rng() % 3);
  for (int e = 0; e < edits && !targets.empty(); ++e) poke(f, targets[rng() % targets.size()], rng);
  H5Fflush(f, H5F_SCOPE_GLOBAL);
  const ssize_t len = H5Fget_file_image(f, nullptr, 0);
  std::size_t out = 0;
  if (len > 0 && static_cast<std::size_t>(len) <= max_size) {
    H5Fget_file_image(f, data, static_cast<std::size_t>(len));
    out = static_cast<std::size_t>(len);
  }
  H5Fclose(f);
  return out;
}

}  // namespace bpm_fuzz

namespace bpm_fuzz {

// mutate_h5 in a forked child: the inputs it opens are damaged files too, and HDF5 1.10
// crashes on some of them (in H5Aiterate2, H5Dwrite): a crash of the mutator is no
// finding of the reader's. The child hands the new image back through a pipe.
inline std::size_t mutate_h5_isolated(std::uint8_t* data, std::size_t size, std::size_t max_size, unsigned seed) {
  int fd[2];
  if (::pipe(fd) != 0) return 0;
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(fd[0]);
    ::close(fd[1]);
    return 0;
  }
  if (pid == 0) {
    ::close(fd[0]);
#if defined(__has_feature)
#if __has_feature(address_sanitizer)
    __sanitizer_set_report_path("/dev/null");
    __sanitizer_set_death_callback(nullptr);  // a fuzzer's would report it as its own
#endif
#endif
    for (int sig : {SIGSEGV, SIGBUS, SIGABRT, SIGFPE, SIGILL, SIGALRM}) ::signal(sig, SIG_DFL);
    ::alarm(10);
    std::vector<std::uint8_t> image(data, data + size);
    image.resize(max_size);
    const std::size_t n = mutate_h5(image.data(), size, max_size, seed);
    const std::uint64_t len = n;
    bool ok = ::write(fd[1], &len, sizeof len) == sizeof len;
    for (std::size_t done = 0; ok && done < n;) {
      const ssize_t w = ::write(fd[1], image.data() + done, n - done);
      ok = w > 0;
      done += ok ? static_cast<std::size_t>(w) : 0;
    }
    ::_exit(ok ? 0 : 1);
  }
  ::close(fd[1]);
  std::uint64_t len = 0;
  std::vector<std::uint8_t> got;
  bool ok = ::read(fd[0], &len, sizeof len) == sizeof len && len <= max_size;
  if (ok) got.resize(len);
  for (std::size_t done = 0; ok && done < len;) {
    const ssize_t r = ::read(fd[0], got.data() + done, len - done);
    ok = r > 0;
    done += ok ? static_cast<std::size_t>(r) : 0;
  }
  ::close(fd[0]);
  int status = 0;
  ::waitpid(pid, &status, 0);
  if (!ok || len == 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) return 0;
  std::memcpy(data, got.data(), len);
  return len;
}

}  // namespace bpm_fuzz

extern "C" std::size_t LLVMFuzzerCustomMutator(std::uint8_t* data, std::size_t size, std::size_t max_size,
                                                unsigned int seed) {
  if (seed % 2 == 0) {
    if (const std::size_t n = bpm_fuzz::mutate_h5_isolated(data, size, max_size, seed); n > 0) return n;
  }
  return LLVMFuzzerMutate(data, size, max_size);
}
