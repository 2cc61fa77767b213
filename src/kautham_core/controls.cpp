#include "controls.h"

#include <tinyxml2.h>

#include <cmath>
#include <map>

#include "error.h"
#include "xml_input.h"

namespace kautham {

namespace {
int parameter_index(const tinyxml2::XMLElement* dof, const std::map<std::string, int>& index, const std::string& file) {
  const char* name = dof->Attribute("name");
  if (!name) throw Error(file, where(dof), "missing attribute 'name'");
  auto it = index.find(name);
  if (it == index.end()) {
    std::string known;
    for (const auto& [n, i] : index) known += (known.empty() ? "" : ", ") + n;
    throw Error(file, where(dof), "unknown DOF '" + excerpt(name) + "' (known: " + known + ")");
  }
  return it->second;
}
}  // namespace

ControlSet ControlSet::read(const std::string& path, const std::vector<std::string>& parameter_names,
                            const Eigen::VectorXd& default_offsets) {
  require_regular_file(path);
  tinyxml2::XMLDocument doc;
  if (doc.LoadFile(path.c_str()) != tinyxml2::XML_SUCCESS)
    throw Error(path, doc.ErrorLineNum() ? "line " + std::to_string(doc.ErrorLineNum()) : "", std::string("cannot read controls: ") + doc.ErrorName());
  return from_document(doc, path, parameter_names, default_offsets);
}

ControlSet ControlSet::parse(const std::string& xml, const std::vector<std::string>& parameter_names, const Eigen::VectorXd& default_offsets) {
  tinyxml2::XMLDocument doc;
  if (doc.Parse(xml.c_str(), xml.size()) != tinyxml2::XML_SUCCESS)
    throw Error("(control set text)", doc.ErrorLineNum() ? "line " + std::to_string(doc.ErrorLineNum()) : "",
                std::string("cannot read controls: ") + doc.ErrorName());
  return from_document(doc, "(control set text)", parameter_names, default_offsets);
}

ControlSet ControlSet::from_document(const tinyxml2::XMLDocument& doc, const std::string& path, const std::vector<std::string>& parameter_names,
                                     const Eigen::VectorXd& default_offsets) {
  const tinyxml2::XMLElement* root = doc.RootElement();
  if (!root || std::string(root->Name()) != "ControlSet") throw Error(path, "", "expected the root element <ControlSet>");
  std::map<std::string, int> index;
  for (size_t i = 0; i < parameter_names.size(); ++i) index[parameter_names[i]] = static_cast<int>(i);
  ControlSet set;
  set.file_ = path;
  set.offset_ = default_offsets;
  set.named_.assign(parameter_names.size(), false);
  std::vector<Eigen::VectorXd> columns;
  for (const tinyxml2::XMLElement* e = root->FirstChildElement(); e; e = e->NextSiblingElement()) {
    const std::string tag = e->Name();
    if (tag == "Offset") {
      for (const tinyxml2::XMLElement* d = e->FirstChildElement("DOF"); d; d = d->NextSiblingElement("DOF")) {
        const int i = parameter_index(d, index, path);
        set.offset_[i] = number_attribute(d, "value", path, true, 0);
        set.named_[i] = true;
      }
    } else if (tag == "Control") {
      const char* name = e->Attribute("name");
      if (!name) throw Error(path, where(e), "missing attribute 'name'");
      const double eig = number_attribute(e, "eigValue", path, false, 1);
      Eigen::VectorXd column = Eigen::VectorXd::Zero(static_cast<int>(parameter_names.size()));
      for (const tinyxml2::XMLElement* d = e->FirstChildElement("DOF"); d; d = d->NextSiblingElement("DOF")) {
        const int i = parameter_index(d, index, path);
        column[i] = eig * number_attribute(d, "value", path, true, 0);
        set.named_[i] = true;
      }
      set.names_.push_back(name);
      columns.push_back(column);
    } else {
      throw Error(path, where(e), "unknown element: expected <Offset> or <Control>");
    }
  }
  if (columns.empty()) throw Error(path, "", "no <Control> in the control set");
  set.map_.resize(static_cast<int>(parameter_names.size()), static_cast<int>(columns.size()));
  for (size_t j = 0; j < columns.size(); ++j) set.map_.col(static_cast<int>(j)) = columns[j];
  set.finish();
  return set;
}

ControlSet ControlSet::one_per_parameter(const std::vector<std::string>& parameter_names, const std::vector<int>& controlled,
                                         const Eigen::VectorXd& default_offsets) {
  ControlSet set;
  set.offset_ = default_offsets;
  set.named_.assign(parameter_names.size(), false);
  set.map_ = Eigen::MatrixXd::Zero(static_cast<int>(parameter_names.size()), static_cast<int>(controlled.size()));
  for (size_t j = 0; j < controlled.size(); ++j) {
    set.names_.push_back(parameter_names[controlled[j]]);
    set.map_(controlled[j], static_cast<int>(j)) = 1;
    set.offset_[controlled[j]] = 0.5;
    set.named_[controlled[j]] = true;
  }
  set.finish();
  return set;
}

void ControlSet::finish() {
  // Eigen's decomposition does not take an empty matrix (a problem whose robots have nothing to move).
  pseudo_inverse_ = map_.cols() == 0 ? Eigen::MatrixXd(0, map_.rows()) : Eigen::MatrixXd(map_.completeOrthogonalDecomposition().pseudoInverse());
}

Eigen::VectorXd ControlSet::parameters(const double* controls) const {
  Eigen::Map<const Eigen::VectorXd> c(controls, size());
  return parameters_unclamped(c).cwiseMax(0.0).cwiseMin(1.0);
}

Eigen::VectorXd ControlSet::parameters_unclamped(const Eigen::VectorXd& controls) const {
  return offset_ + map_ * (controls.array() - 0.5).matrix();
}

Eigen::VectorXd ControlSet::controls_for(const Eigen::VectorXd& parameters) const {
  Eigen::VectorXd c = (pseudo_inverse_ * (parameters - offset_)).array() + 0.5;
  return c.cwiseMax(0.0).cwiseMin(1.0);
}

}  // namespace kautham
