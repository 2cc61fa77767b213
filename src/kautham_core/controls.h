// A control set (.cntr): an affine map from controls in [0,1] to normalised DOF parameters in [0,1],
// p = offset + M (c - 0.5), clamped, and its least-squares inverse.
#pragma once
#include <Eigen/Dense>
#include <tinyxml2.h>
#include <string>
#include <vector>

namespace kautham {

class ControlSet {
 public:
  // parameter_names: every DOF parameter of the scene ("robot/X", ..., "robot/<child link>").
  // default_offsets: the offset of each parameter when the file gives none (Kautham: 0.5 for all).
  static ControlSet read(const std::string& path, const std::vector<std::string>& parameter_names,
                         const Eigen::VectorXd& default_offsets);
  // The same from XML text (Kautham's *Stream services).
  static ControlSet parse(const std::string& xml, const std::vector<std::string>& parameter_names, const Eigen::VectorXd& default_offsets);
  // One control per given parameter index.
  static ControlSet one_per_parameter(const std::vector<std::string>& parameter_names, const std::vector<int>& controlled,
                                      const Eigen::VectorXd& default_offsets);

  int size() const { return static_cast<int>(names_.size()); }
  const std::vector<std::string>& names() const { return names_; }
  const std::string& file() const { return file_; }
  const Eigen::MatrixXd& matrix() const { return map_; }
  const Eigen::VectorXd& offsets() const { return offset_; }
  // Whether the file names the parameter (in <Offset> or in a <Control>): a robot's base moves only
  // when its control set names one of its base DOFs.
  bool names(int parameter) const { return named_[parameter]; }

  Eigen::VectorXd parameters(const double* controls) const;          // clamped to [0, 1]
  Eigen::VectorXd parameters_unclamped(const Eigen::VectorXd& controls) const;
  // Controls whose parameters are closest (least squares) to the given ones, clamped to [0, 1].
  Eigen::VectorXd controls_for(const Eigen::VectorXd& parameters) const;

 private:
  std::string file_;
  std::vector<std::string> names_;
  Eigen::MatrixXd map_;       // parameters x controls: eigValue * value
  Eigen::VectorXd offset_;
  Eigen::MatrixXd pseudo_inverse_;
  std::vector<bool> named_;
  void finish();
  static ControlSet from_document(const tinyxml2::XMLDocument& doc, const std::string& path, const std::vector<std::string>& parameter_names,
                                  const Eigen::VectorXd& default_offsets);
};

}  // namespace kautham
