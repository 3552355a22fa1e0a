#pragma once
// VerifiedCache: results kept by key together with the input they were made
// from, and handed out again only when the caller's input matches that input
// (the caller decides what matching is: the same bytes, bitwise the same
// columns), so a cached result is always what computing it now would give.
// Thread-safe (a Monte Carlo campaign's workers build their models at the
// same time); at most max_size units of input (the caller's unit: bytes,
// values) are held, and storing beyond that empties the cache first.
// Used for the parsed CSV files (io/csv_table.cpp) and the long tables built
// from their columns (sim/config/aero_config.cpp).

#include <cstddef>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <utility>

namespace rlvsim {

template <typename Input, typename Result>
class VerifiedCache {
 public:
  explicit VerifiedCache(std::size_t max_size) : max_size_(max_size) {}

  /// The result stored under key if matches(its input) is true.
  template <typename Matches>
  std::optional<Result> find(const std::string& key, const Matches& matches) const {
    const std::lock_guard<std::mutex> lock(mutex_);
    const auto it = entries_.find(key);
    if (it == entries_.end() || !matches(it->second.input)) return std::nullopt;
    return it->second.result;
  }

  /// Stores result under key with its input (size: in the cache's unit);
  /// an input larger than the whole cache is not kept.
  void store(const std::string& key, Input input, std::size_t size, const Result& result) {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (size > max_size_) return;
    if (const auto it = entries_.find(key); it != entries_.end()) {
      held_ -= it->second.size;
      entries_.erase(it);
    }
    if (held_ + size > max_size_) {
      entries_.clear();
      held_ = 0;
    }
    held_ += size;
    entries_.emplace(key, Entry{std::move(input), size, result});
  }

 private:
  struct Entry {
    Input input;
    std::size_t size = 0;
    Result result;
  };
  std::size_t max_size_;
  mutable std::mutex mutex_;
  std::map<std::string, Entry> entries_;
  std::size_t held_ = 0;
};

}  // namespace rlvsim
