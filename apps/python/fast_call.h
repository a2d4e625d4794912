#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <bit>
#include <exception>
#include <string>

namespace uavsim::python {

// The per-step calls of the environments as plain CPython methods, past pybind11's dispatcher:
// a step's C++ is a microsecond or two, and the dispatcher's argument vectors, type lookups
// and casts cost about as much again. What a method of pybind11 gives (its C++ object, its
// exceptions translated as pybind11 translates them) is done here for the few that need it.

// The C++ object of `self`, an instance of T's class (or a Python subclass of it). Throws
// TypeError when its __init__ has not run.
template <typename T>
T& selfOf(PyObject* self) {
  static const pybind11::detail::type_info* const type =
      pybind11::detail::get_type_info(typeid(T), /*throw_if_missing=*/true);
  const pybind11::detail::value_and_holder v =
      reinterpret_cast<pybind11::detail::instance*>(self)->get_value_and_holder(type);
  if (!v.holder_constructed()) {
    throw pybind11::type_error(std::string(type->type->tp_name) + ": __init__ was not called");
  }
  return *v.template value_ptr<T>();
}

// f()'s new reference, or null with the Python error set for what it threw (as pybind11's
// dispatcher does: error_already_set restored, the registered translators for the rest).
template <typename F>
PyObject* translated(F&& f) noexcept {
  try {
    return f().release().ptr();
  } catch (pybind11::error_already_set& e) {
    e.restore();
  } catch (...) {
    if (!pybind11::detail::apply_exception_translators(
            pybind11::detail::get_local_internals().registered_exception_translators) &&
        !pybind11::detail::apply_exception_translators(
            pybind11::detail::get_internals().registered_exception_translators)) {
      PyErr_SetString(PyExc_SystemError, "an exception escaped the exception translators");
    }
  }
  return nullptr;
}

// The one argument `name` of a METH_FASTCALL | METH_KEYWORDS call (positional or by keyword),
// or null when not given. Throws TypeError for other arguments.
inline PyObject* oneArgument(const char* method, const char* name, PyObject* const* args,
                             Py_ssize_t nargs, PyObject* kwnames) {
  const Py_ssize_t keywords = kwnames ? PyTuple_GET_SIZE(kwnames) : 0;
  if (nargs + keywords > 1) {
    throw pybind11::type_error(std::string(method) + "() takes one argument, " + name);
  }
  if (keywords == 1 && PyUnicode_CompareWithASCIIString(PyTuple_GET_ITEM(kwnames, 0), name) != 0) {
    throw pybind11::type_error(std::string(method) + "() takes one argument, " + name);
  }
  return nargs + keywords == 1 ? args[0] : nullptr;
}

// Adds `def` (static storage) to a pybind11 class as a method.
inline void addMethod(const pybind11::handle& cls, PyMethodDef* def) {
  pybind11::object method = pybind11::reinterpret_steal<pybind11::object>(
      PyDescr_NewMethod(reinterpret_cast<PyTypeObject*>(cls.ptr()), def));
  if (!method) throw pybind11::error_already_set();
  pybind11::setattr(cls, def->ml_name, method);
}

// A new 1-D or 2-D array of numpy type number `type_num`, uninitialised, and its data: numpy's
// C API without pybind11's shape vectors and dtype lookups.
template <typename T>
pybind11::array newArray(int type_num, pybind11::ssize_t rows, pybind11::ssize_t cols, T** data) {
  const pybind11::detail::npy_api& api = pybind11::detail::npy_api::get();
  const Py_intptr_t dims[2] = {rows, cols};
  PyObject* descr = api.PyArray_DescrFromType_(type_num);  // NewFromDescr steals it
  if (descr == nullptr) throw pybind11::error_already_set();
  PyObject* a = api.PyArray_NewFromDescr_(api.PyArray_Type_, descr, cols > 0 ? 2 : 1, dims, nullptr,
                                          nullptr, 0, nullptr);
  if (a == nullptr) throw pybind11::error_already_set();
  *data = reinterpret_cast<T*>(pybind11::detail::array_proxy(a)->data);
  return pybind11::reinterpret_steal<pybind11::array>(a);
}

// The data of `obj` when it is an aligned C-contiguous numpy array of type number `type_num`
// in native byte order, of shape (rows,) (cols 0) or (rows, cols): what a policy hands a step.
// Else null.
template <typename T>
const T* exactArray(PyObject* obj, int type_num, pybind11::ssize_t rows,
                    pybind11::ssize_t cols = 0) {
  const pybind11::detail::npy_api& api = pybind11::detail::npy_api::get();
  if (!api.PyArray_Check_(obj)) return nullptr;
  const pybind11::detail::PyArray_Proxy* a = pybind11::detail::array_proxy(obj);
  const pybind11::detail::PyArrayDescr_Proxy* d =
      pybind11::detail::array_descriptor_proxy(a->descr);
  constexpr char kSwapped = std::endian::native == std::endian::little ? '>' : '<';
  constexpr int kFlags = pybind11::detail::npy_api::NPY_ARRAY_C_CONTIGUOUS_ |
                         pybind11::detail::npy_api::NPY_ARRAY_ALIGNED_;
  const bool shape = cols > 0 ? a->nd == 2 && a->dimensions[0] == rows && a->dimensions[1] == cols
                              : a->nd == 1 && a->dimensions[0] == rows;
  if (!shape || (a->flags & kFlags) != kFlags || d->type_num != type_num ||
      d->byteorder == kSwapped) {
    return nullptr;
  }
  return reinterpret_cast<const T*>(a->data);
}

}  // namespace uavsim::python
