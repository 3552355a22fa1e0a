#include "model/state_layout.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace rlvsim {

StateBlock StateLayout::add_block(const std::string& name, std::size_t size,
                                  const std::string& units, double absolute_tolerance) {
  if (name.empty()) throw std::invalid_argument("state block: empty name");
  if (has_block(name)) throw std::invalid_argument("state block \"" + name + "\" declared twice");
  if (size == 0) throw std::invalid_argument("state block \"" + name + "\": size 0");
  if (!(absolute_tolerance > 0.0) || !std::isfinite(absolute_tolerance)) {
    throw std::invalid_argument("state block \"" + name +
                                "\": absolute tolerance must be a positive number");
  }
  blocks_.push_back(StateBlockInfo{name, size_, size, units, absolute_tolerance});
  StateBlock handle{size_, size};
  size_ += size;
  return handle;
}

bool StateLayout::has_block(const std::string& name) const {
  for (const auto& b : blocks_) {
    if (b.name == name) return true;
  }
  return false;
}

StateBlock StateLayout::block(const std::string& name) const {
  for (const auto& b : blocks_) {
    if (b.name == name) return StateBlock{b.offset, b.size};
  }
  std::ostringstream msg;
  msg << "no state block named \"" << name << "\" (blocks:";
  for (const auto& b : blocks_) msg << ' ' << b.name;
  msg << ')';
  throw std::out_of_range(msg.str());
}

std::vector<double> StateLayout::absolute_tolerances() const {
  std::vector<double> tol(size_);
  for (const auto& b : blocks_) {
    for (std::size_t i = 0; i < b.size; ++i) tol[b.offset + i] = b.absolute_tolerance;
  }
  return tol;
}

std::size_t StateLayout::set_absolute_tolerance(const std::string& pattern, double absolute_tolerance) {
  if (!(absolute_tolerance > 0.0) || !std::isfinite(absolute_tolerance)) {
    throw std::invalid_argument("state blocks \"" + pattern + "\": absolute tolerance must be a positive number");
  }
  const bool prefix = !pattern.empty() && pattern.back() == '*';
  const std::string stem = prefix ? pattern.substr(0, pattern.size() - 1) : pattern;
  std::size_t count = 0;
  for (auto& b : blocks_) {
    if (prefix ? b.name.starts_with(stem) : b.name == stem) {
      b.absolute_tolerance = absolute_tolerance;
      ++count;
    }
  }
  return count;
}

std::vector<std::string> StateLayout::component_names() const {
  std::vector<std::string> names;
  names.reserve(size_);
  for (const auto& b : blocks_) {
    if (b.size == 1) {
      names.push_back(b.name);
    } else {
      for (std::size_t i = 0; i < b.size; ++i) names.push_back(b.name + "[" + std::to_string(i) + "]");
    }
  }
  return names;
}

std::string StateLayout::block_of_component(std::size_t i) const {
  for (const auto& b : blocks_) {
    if (i >= b.offset && i < b.offset + b.size) return b.name;
  }
  return {};
}

std::string StateLayout::first_non_finite(std::span<const double> y) const {
  for (const auto& b : blocks_) {
    for (std::size_t i = 0; i < b.size && b.offset + i < y.size(); ++i) {
      const double v = y[b.offset + i];
      if (!std::isfinite(v)) {
        std::ostringstream msg;
        msg << b.name;
        if (b.size > 1) msg << '[' << i << ']';
        msg << " is " << v;
        return msg.str();
      }
    }
  }
  return {};
}

}  // namespace rlvsim
