#include "apps/python/array_ring.h"

#include "apps/python/fast_call.h"

namespace uavsim::python {
namespace {

// numpy's PyArrayObject_fields to its weak reference list (pybind11's proxy stops at flags).
struct ArrayFields {
  pybind11::detail::PyArray_Proxy proxy;
  PyObject* weakreflist;
};

}  // namespace

ArrayRing::ArrayRing(int type_num, pybind11::ssize_t rows, pybind11::ssize_t cols)
    : type_num_(type_num), rows_(rows), cols_(cols) {}

bool ArrayRing::free(const Held& held) const {
  if (!held.array || Py_REFCNT(held.array.ptr()) != 1) return false;
  const auto* fields = reinterpret_cast<const ArrayFields*>(held.array.ptr());
  const pybind11::detail::PyArray_Proxy& a = fields->proxy;
  using api = pybind11::detail::npy_api;
  constexpr int kFlags = api::NPY_ARRAY_C_CONTIGUOUS_ | api::NPY_ARRAY_ALIGNED_ |
                         api::NPY_ARRAY_WRITEABLE_ | api::NPY_ARRAY_OWNDATA_;
  // What a holder could have changed in place before letting go (a.shape = ..., a.dtype = ...,
  // a.flags.writeable = False, a weak reference).
  const bool shape = cols_ > 0 ? a.nd == 2 && a.dimensions[0] == rows_ && a.dimensions[1] == cols_
                               : a.nd == 1 && a.dimensions[0] == rows_;
  return shape && fields->weakreflist == nullptr && a.data == held.data && a.descr == held.descr &&
         a.base == nullptr && (a.flags & kFlags) == kFlags;
}

pybind11::object ArrayRing::nextRaw(char** data) {
  for (std::size_t k = 0; k < kArrays; ++k) {
    Held& held = held_[(oldest_ + k) % kArrays];
    if (free(held)) {
      ++reused_;
      *data = held.data;
      return held.array;
    }
  }
  Held& held = held_[oldest_];
  oldest_ = (oldest_ + 1) % kArrays;
  held.array = newArray(type_num_, rows_, cols_, &held.data);
  held.descr = pybind11::detail::array_proxy(held.array.ptr())->descr;
  ++made_;
  *data = held.data;
  return held.array;
}

}  // namespace uavsim::python
