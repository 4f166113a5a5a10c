// The _sinew extension module: sinew::Interpreter for Python (python/sinew/__init__.py wraps it
// into the documented API, docs/python.md). Runs release the GIL; pages come back as NumPy
// arrays that own the rendered bytes.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <sstream>
#include <string>
#include <vector>

#include "sinew/sinew.h"

namespace py = pybind11;

namespace {

sinew::PixelFormat pixelFormat(const std::string& name) {
  if (name == "rgba8") return sinew::PixelFormat::RGBA8;
  if (name == "rgba16") return sinew::PixelFormat::RGBA16;
  if (name == "float32") return sinew::PixelFormat::RGBAFloat32;
  throw py::value_error("pixel format must be 'rgba8', 'rgba16' or 'float32', not '" + name + "'");
}

template <typename Sample>
py::array arrayOf(std::vector<uint8_t>* bytes, int width, int height) {
  py::capsule owner(bytes, [](void* p) { delete static_cast<std::vector<uint8_t>*>(p); });
  return py::array_t<Sample>({height, width, 4}, reinterpret_cast<Sample*>(bytes->data()), owner);
}

// A page as an array of shape (height, width, 4) owning the bytes.
py::array toArray(sinew::Raster& page) {
  auto* bytes = new std::vector<uint8_t>(std::move(page.bytes));
  switch (page.format) {
    case sinew::PixelFormat::RGBA8: return arrayOf<uint8_t>(bytes, page.width, page.height);
    case sinew::PixelFormat::RGBA16: return arrayOf<uint16_t>(bytes, page.width, page.height);
    case sinew::PixelFormat::RGBAFloat32: break;
  }
  return arrayOf<float>(bytes, page.width, page.height);
}

// One run, its result as a dict for the Python side: output, messages, pages, output_error,
// quit, error (None or a dict of name, command, stack, report) and images (NumPy arrays).
py::dict run(sinew::Interpreter& interpreter, const std::string& kind, const py::object& source,
             const std::string& format) {
  std::vector<sinew::Raster> rasters;
  // The handler points into this call: whatever happens, it is gone when the call is.
  struct Delivery {
    sinew::Interpreter& interpreter;
    bool rasters;
    ~Delivery() {
      if (rasters) interpreter.discardPages();
    }
  } delivery{interpreter, !format.empty()};
  if (delivery.rasters) {
    interpreter.renderPagesTo(pixelFormat(format), [&](sinew::Raster page) { rasters.push_back(std::move(page)); });
  }
  sinew::RunResult r;
  if (kind == "file") {
    std::string path = py::str(source);
    py::gil_scoped_release release;
    r = interpreter.runFile(path);
  } else {
    std::string program = py::isinstance<py::bytes>(source) ? std::string(source.cast<py::bytes>())
                                                            : source.cast<std::string>();
    py::gil_scoped_release release;
    if (kind == "stream") {
      std::istringstream in(std::move(program));
      r = interpreter.runStream(in, "%bytes");
    } else {
      r = interpreter.runString(program);
    }
  }
  py::dict d;
  d["output"] = py::bytes(r.output);
  d["messages"] = py::bytes(r.messages);
  d["pages"] = r.pages;
  d["output_error"] = r.outputError;
  d["quit"] = r.quit;
  if (r.error) {
    py::dict e;
    e["name"] = r.error->name;
    e["command"] = r.error->command;
    e["stack"] = r.error->operandStack;
    e["report"] = r.error->report;
    d["error"] = e;
  } else {
    d["error"] = py::none();
  }
  py::list images;
  for (sinew::Raster& page : rasters) {
    py::dict image;
    image["page"] = page.pageNumber;
    image["dpi"] = py::make_tuple(page.xResolution, page.yResolution);
    image["array"] = toArray(page);
    images.append(image);
  }
  d["images"] = images;
  return d;
}

}  // namespace

PYBIND11_MODULE(_sinew, m) {
  m.doc() = "sinew's C++ API (use the sinew package, which wraps it)";
  m.attr("__version__") = sinew::version();

  py::class_<sinew::Options>(m, "Options")
      .def(py::init<>())
      .def_readwrite("x_resolution", &sinew::Options::xResolution)
      .def_readwrite("y_resolution", &sinew::Options::yResolution)
      .def_readwrite("page_width_points", &sinew::Options::pageWidthPoints)
      .def_readwrite("page_height_points", &sinew::Options::pageHeightPoints)
      .def_readwrite("width_pixels", &sinew::Options::widthPixels)
      .def_readwrite("height_pixels", &sinew::Options::heightPixels)
      .def_readwrite("safer", &sinew::Options::safer)
      .def_readwrite("readable_paths", &sinew::Options::readablePaths)
      .def_readwrite("font_path", &sinew::Options::fontSearchPath)
      .def_property("max_memory_mb", [](const sinew::Options& o) { return o.budgets.maxMemoryMB; },
                    [](sinew::Options& o, double v) { o.budgets.maxMemoryMB = v; })
      .def_property("max_operations", [](const sinew::Options& o) { return o.budgets.maxOperations; },
                    [](sinew::Options& o, unsigned long long v) { o.budgets.maxOperations = v; })
      .def_property("timeout", [](const sinew::Options& o) { return o.budgets.timeoutSeconds; },
                    [](sinew::Options& o, double v) { o.budgets.timeoutSeconds = v; })
      .def_readwrite("threads", &sinew::Options::threads)
      .def_readwrite("antialias", &sinew::Options::antialias)
      .def_readwrite("linear_blend", &sinew::Options::linearBlend)
      .def_readwrite("transparent", &sinew::Options::transparentBackground)
      .def_readwrite("draft", &sinew::Options::draft)
      .def_readwrite("quiet", &sinew::Options::quiet)
      .def_readwrite("first_page", &sinew::Options::firstPage)
      .def_readwrite("last_page", &sinew::Options::lastPage)
      .def("define", [](sinew::Options& o, const std::string& name, const std::string& value, bool isString) {
        o.definitions.push_back({name, value, isString});
      });

  py::class_<sinew::Interpreter>(m, "Interpreter")
      .def(py::init<sinew::Options>())
      .def("run", &run, py::arg("kind"), py::arg("source"), py::arg("format") = "")
      .def("write_pages_to", [](sinew::Interpreter& i, const std::string& path, const std::string& device) {
        try {
          i.writePagesTo(path, device);
        } catch (const std::invalid_argument& e) {
          throw py::value_error(e.what());
        }
      })
      .def("discard_pages", &sinew::Interpreter::discardPages)
      .def("set_page_range", &sinew::Interpreter::setPageRange)
      .def("reset", &sinew::Interpreter::reset);
}
