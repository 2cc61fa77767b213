// Scenes written to a temporary folder by the tests: URDFs, meshes, control sets, problems.
#pragma once
#include <ompl/util/RandomNumbers.h>

#include "error.h"

#include <filesystem>
#include <functional>
#include <fstream>
#include <string>

namespace kautham::test {

namespace fs = std::filesystem;

class TempDir {
 public:
  TempDir() {
    path_ = fs::temp_directory_path() / ("kautham_test_" + std::to_string(::getpid()) + "_" + std::to_string(counter()++));
    fs::create_directories(path_);
  }
  ~TempDir() { fs::remove_all(path_); }
  std::string write(const std::string& name, const std::string& text) const {
    const fs::path p = path_ / name;
    fs::create_directories(p.parent_path());
    std::ofstream(p) << text;
    return p.string();
  }
  std::string path(const std::string& name) const { return (path_ / name).string(); }

 private:
  static int& counter() { static int c = 0; return c; }
  fs::path path_;
};

// A one-link URDF whose link has the given geometry element, drawn as it is checked.
inline std::string body_urdf(const std::string& name, const std::string& geometry, const std::string& xyz = "0 0 0") {
  const std::string element = "<origin xyz=\"" + xyz + "\"/><geometry>" + geometry + "</geometry>";
  return "<?xml version=\"1.0\"?><robot name=\"" + name + "\"><link name=\"body\"><visual>" + element + "</visual><collision>" + element +
         "</collision></link></robot>";
}

// A problem with one robot moving in X and Y over [lo, hi] and the given obstacles
// (urdf file, name, x, y, z).
struct Placed {
  std::string urdf, name;
  double x, y, z;
};
inline std::string planar_problem(const std::string& robot_urdf, double lo, double hi, const std::vector<Placed>& obstacles,
                                  const std::string& extra = "") {
  std::string xml = "<?xml version=\"1.0\"?><Problem name=\"t\"><Robot robot=\"" + robot_urdf + "\" scale=\"1\">"
                    "<Limits name=\"X\" min=\"" + std::to_string(lo) + "\" max=\"" + std::to_string(hi) + "\"/>"
                    "<Limits name=\"Y\" min=\"" + std::to_string(lo) + "\" max=\"" + std::to_string(hi) + "\"/>"
                    "<Limits name=\"Z\" min=\"0\" max=\"0\"/><Home X=\"0\" Y=\"0\" Z=\"0\" WX=\"0\" WY=\"0\" WZ=\"1\" TH=\"0\"/></Robot>";
  for (const Placed& o : obstacles)
    xml += "<Obstacle obstacle=\"" + o.urdf + "\"><Home X=\"" + std::to_string(o.x) + "\" Y=\"" + std::to_string(o.y) + "\" Z=\"" +
           std::to_string(o.z) + "\" WX=\"0\" WY=\"0\" WZ=\"1\" TH=\"0\"/><KauthamName name=\"" + o.name + "\"/></Obstacle>";
  return xml + extra + "</Problem>";
}

// Where the demo's files are (the tests run from anywhere).
inline std::string demo_file(const std::string& name) { return std::string(FLEXTAMP_SOURCE_DIR) + "/demo/tiago_kitchen/" + name; }
// The "real material" fixtures (test/data/kautham/real/, written by its make_fixtures.py).
inline std::string real_file(const std::string& name) { return std::string(FLEXTAMP_SOURCE_DIR) + "/test/data/kautham/real/" + name; }

// The message of the kautham::Error that f throws; "" when it throws none.
inline std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

// Unit tests use one fixed seed for OMPL's random numbers.
inline const bool kSeeded = (ompl::RNG::setSeed(42), true);

}  // namespace kautham::test
