#pragma once
// RAII ownership of one HDF5 C-API identifier (hid_t), closed with the close
// function of its kind, plus the two error helpers every HDF5 user in io/ needs.
//
// Why: the HDF5 C API hands out integer identifiers that must each be closed
// with the matching H5?close; forgetting one keeps the file open (H5Fclose only
// really closes a file when its last object is closed). Hdf5Handle<Close> owns
// one identifier, is move-only, and closes it in its destructor, ignoring the
// status there (destructors never throw). Call close() to see the status.
//
// Kinds (aliases below): FileHandle (H5Fclose), GroupHandle (H5Gclose),
// DatasetHandle (H5Dclose), DataspaceHandle (H5Sclose), DatatypeHandle
// (H5Tclose), AttributeHandle (H5Aclose), PropertyListHandle (H5Pclose).
// A negative identifier (how every HDF5 create/open call reports failure) is
// held as "not valid" and never closed; the caller checks valid() and throws.
//
// Error helpers (per thread: the Debian build is thread-safe, where HDF5's
// error settings are per thread, so callers invoke the first at each entry point):
//  - silence_hdf5_error_printing(): replaces HDF5's automatic printing of its
//    error stack to stderr by a silent recorder (H5Eset_auto2(H5E_DEFAULT,
//    recorder, nullptr) rather than nullptr), so that users see only our
//    std::runtime_error, yet it can say why. Also forgets any earlier reason.
//  - hdf5_error_reason(): the description of the innermost error of the last
//    failed HDF5 call on this thread (e.g. "unable to open file: name =
//    '/x/y.h5', errno = 2, error message = 'No such file or directory' ..."),
//    or "" if none; forgets it. Recorded when the failing API call returns, so
//    it survives the H5?close calls that RAII makes while unwinding (each API
//    call clears HDF5's own error stack on entry). Its first call also calls
//    H5dont_atexit() (see there why).
//  - hdf5_lock_hint(reason): for a reason that says HDF5 could not lock the
//    file, a hint on what to do (another program holds it, or the file system
//    has no locks: HDF5_USE_FILE_LOCKING); "" otherwise.
//
// Limits: not thread-safe per object (as with any handle); identifiers
// obtained elsewhere can be adopted with the explicit constructor.

#include <hdf5.h>

#include <string>
#include <utility>

namespace rlvsim {

/// Owns one HDF5 identifier, closed with Close (e.g. &H5Dclose).
template <herr_t (*Close)(hid_t)>
class Hdf5Handle {
 public:
  Hdf5Handle() = default;
  /// Adopts id; a negative id (failed create/open) is held as not valid.
  explicit Hdf5Handle(hid_t id) : id_(id) {}
  ~Hdf5Handle() { static_cast<void>(close()); }

  Hdf5Handle(const Hdf5Handle&) = delete;
  Hdf5Handle& operator=(const Hdf5Handle&) = delete;
  Hdf5Handle(Hdf5Handle&& other) noexcept : id_(std::exchange(other.id_, H5I_INVALID_HID)) {}
  Hdf5Handle& operator=(Hdf5Handle&& other) noexcept {
    if (this != &other) {
      static_cast<void>(close());
      id_ = std::exchange(other.id_, H5I_INVALID_HID);
    }
    return *this;
  }

  /// The identifier, for HDF5 calls (H5I_INVALID_HID when not valid).
  hid_t get() const { return id_; }
  /// True when the handle holds an identifier to close.
  bool valid() const { return id_ >= 0; }
  /// Closes now; returns the close status (0 when nothing was held).
  herr_t close() {
    herr_t status = 0;
    if (valid()) status = Close(id_);
    id_ = H5I_INVALID_HID;
    return status;
  }

 private:
  hid_t id_ = H5I_INVALID_HID;
};

using FileHandle = Hdf5Handle<&H5Fclose>;
using GroupHandle = Hdf5Handle<&H5Gclose>;
using DatasetHandle = Hdf5Handle<&H5Dclose>;
using DataspaceHandle = Hdf5Handle<&H5Sclose>;
using DatatypeHandle = Hdf5Handle<&H5Tclose>;
using AttributeHandle = Hdf5Handle<&H5Aclose>;
using PropertyListHandle = Hdf5Handle<&H5Pclose>;

namespace detail {
/// Innermost error description of the last failed HDF5 call on this thread.
inline thread_local std::string last_hdf5_error_reason;

/// H5E_auto2_t: records the innermost error of the failed call's stack, prints nothing.
inline herr_t record_hdf5_error(hid_t error_stack, void* /*client_data*/) {
  const auto take_innermost = [](unsigned n, const H5E_error2_t* error, void* data) -> herr_t {
    // H5E_WALK_UPWARD starts at the innermost error (n == 0), where it happened.
    if (n == 0 && error != nullptr && error->desc != nullptr) *static_cast<std::string*>(data) = error->desc;
    return 0;
  };
  last_hdf5_error_reason.clear();
  H5Ewalk2(error_stack, H5E_WALK_UPWARD, take_innermost, &last_hdf5_error_reason);
  // The file driver appends its open(2) flags, noise to a user: drop them.
  const std::size_t flags = last_hdf5_error_reason.find(", flags = ");
  if (flags != std::string::npos) last_hdf5_error_reason.erase(flags);
  return 0;
}
}  // namespace detail

/// Stops HDF5 from printing its error stack on this thread; records the reason instead.
inline void silence_hdf5_error_printing() {
  // No library shutdown at exit: after a failed H5Fclose (disk full) HDF5
  // 1.10's atexit handler closes the half-closed file again and crashes
  // (SIGSEGV in H5F__close_cb). Effective only before the library's first
  // use, which every rlvsim HDF5 entry point reaches through here.
  [[maybe_unused]] static const bool no_atexit = (H5dont_atexit(), true);
  detail::last_hdf5_error_reason.clear();
  H5Eset_auto2(H5E_DEFAULT, &detail::record_hdf5_error, nullptr);
}

/// Innermost error description of the last failed HDF5 call on this thread ("" if none).
inline std::string hdf5_error_reason() { return std::exchange(detail::last_hdf5_error_reason, std::string()); }

/// A hint to append to a message whose HDF5 reason is a failed file lock ("" otherwise).
inline std::string hdf5_lock_hint(const std::string& reason) {
  if (reason.find("unable to lock file") == std::string::npos) return "";
  return " (another program may have the file open for writing, e.g. a run still going; on a file system "
         "without locks, set HDF5_USE_FILE_LOCKING=FALSE)";
}

}  // namespace rlvsim
