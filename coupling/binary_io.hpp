#pragma once
// Binary state of the run's parts (checkpoint sections, rollbacks): numbers, strings, point
// arrays and lists of them, little-endian as the machine writes them. The reader trusts nothing:
// every count is checked against the bytes left before anything is allocated, and a short or
// malformed buffer is a capsflow::Error naming it.
#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "common/error.hpp"
#include "meshes/surface_mesh.hpp"

namespace capsflow::coupling {

class ByteWriter {
public:
  template <class T>
  ByteWriter& operator()(const T& v) {
    if constexpr (std::is_arithmetic_v<T>) {
      b_.append(reinterpret_cast<const char*>(&v), sizeof v);
    } else if constexpr (std::is_same_v<T, std::string>) {
      (*this)(static_cast<uint64_t>(v.size()));
      b_.append(v);
    } else if constexpr (std::is_same_v<T, meshes::Points>) {
      (*this)(static_cast<long>(v.rows()));
      b_.append(reinterpret_cast<const char*>(v.data()), sizeof(double) * static_cast<std::size_t>(v.size()));
    } else {  // std::vector of any of the above
      (*this)(static_cast<uint64_t>(v.size()));
      for (const auto& e : v) (*this)(e);
    }
    return *this;
  }
  const std::string& bytes() const { return b_; }
  std::string take() { return std::move(b_); }  // the bytes, leaving the writer empty

private:
  std::string b_;
};

class ByteReader {
public:
  ByteReader(const std::string& bytes, std::string name) : b_(bytes), name_(std::move(name)) {}
  template <class T>
  ByteReader& operator()(T& v) {
    if constexpr (std::is_same_v<T, bool>) {  // any byte but 0 is true (no invalid bool loads)
      need(1, "a flag");
      v = b_[pos_++] != 0;
    } else if constexpr (std::is_arithmetic_v<T>) {
      need(sizeof v, "a number");
      std::memcpy(&v, b_.data() + pos_, sizeof v);
      pos_ += sizeof v;
    } else if constexpr (std::is_same_v<T, std::string>) {
      uint64_t n = 0;
      (*this)(n);
      need(n, "a text field");
      v.assign(b_.data() + pos_, n);
      pos_ += n;
    } else if constexpr (std::is_same_v<T, meshes::Points>) {
      long n = 0;
      (*this)(n);
      if (n < 0 || static_cast<uint64_t>(n) > (b_.size() - pos_) / (3 * sizeof(double)))
        throw Error(name_, 0, "truncated or corrupt state (point count " + std::to_string(n) + ")");
      v.resize(n, 3);
      if (n > 0) std::memcpy(v.data(), b_.data() + pos_, sizeof(double) * static_cast<std::size_t>(v.size()));
      pos_ += sizeof(double) * static_cast<std::size_t>(v.size());
    } else {
      uint64_t n = 0;
      (*this)(n);
      if (n > b_.size() - pos_) throw Error(name_, 0, "truncated or corrupt state (list length)");  // >= 1 byte each
      v.clear();
      for (uint64_t k = 0; k < n; ++k) (*this)(v.emplace_back());
    }
    return *this;
  }
  // The rest of the buffer (a part's own bytes).
  std::string rest() {
    std::string r = b_.substr(pos_);
    pos_ = b_.size();
    return r;
  }
  void expect_end() const {
    if (pos_ != b_.size()) throw Error(name_, 0, "corrupt state (" + std::to_string(b_.size() - pos_) + " bytes too many)");
  }
  const std::string& name() const { return name_; }

private:
  void need(std::size_t n, const char* what) const {
    if (n > b_.size() - pos_) throw Error(name_, 0, std::string("truncated or corrupt state (") + what + ")");
  }
  const std::string& b_;
  std::string name_;
  std::size_t pos_ = 0;
};

}  // namespace capsflow::coupling
