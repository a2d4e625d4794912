#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <array>
#include <cstddef>

namespace uavsim::python {

// The arrays a step returns, handed out again once Python holds none of them: an array whose
// only reference is the ring's (no weak reference, its data, shape, type and flags as made) is
// one nobody can see, so writing it again is the same to every caller as a new array, without
// numpy's allocation and release of one each step (a third of the vector environment's own
// part of a step). A policy that keeps an array (a replay buffer, the previous observation)
// holds a reference, and the ring makes a new one instead.
class ArrayRing {
 public:
  // Arrays of numpy type number `type_num`, of shape (rows,) (cols 0) or (rows, cols).
  ArrayRing(int type_num, pybind11::ssize_t rows, pybind11::ssize_t cols);

  // A free array of the ring, or a new one in place of the oldest; its data in `data`, its
  // contents whatever they were (the caller writes every element). Needs the GIL.
  template <typename T>
  pybind11::object next(T** data) {
    char* d = nullptr;
    pybind11::object a = nextRaw(&d);
    *data = reinterpret_cast<T*>(d);
    return a;
  }

  // Arrays the ring made, and of them those it handed out again (for tests).
  std::size_t made() const { return made_; }
  std::size_t reused() const { return reused_; }

 private:
  // Enough for a loop that keeps the last step's outputs while it makes the next.
  static constexpr std::size_t kArrays = 3;
  struct Held {
    pybind11::object array;
    char* data = nullptr;
    PyObject* descr = nullptr;
  };
  pybind11::object nextRaw(char** data);
  bool free(const Held& held) const;

  int type_num_;
  pybind11::ssize_t rows_;
  pybind11::ssize_t cols_;
  std::array<Held, kArrays> held_;
  std::size_t oldest_ = 0;
  std::size_t made_ = 0;
  std::size_t reused_ = 0;
};

}  // namespace uavsim::python
