// GetPath rows (Kautham's configuration layout): per robot x y z qx qy qz qw of its root link,
// then one value per non-root link in URDF link order, fixed joints as 0.
#pragma once
#include <string>
#include <vector>

#include "parametrisation.h"

namespace kautham {

class RowCodec {
 public:
  void add_robot(const std::string& name, const RobotModel& model);
  const std::vector<std::string>& names() const { return names_; }
  size_t size() const { return names_.size(); }

  std::vector<double> row(const std::vector<RobotState>& states) const;
  // Throws kautham::Error when the row's length is not size() or a quaternion is zero.
  std::vector<RobotState> states(const std::vector<double>& row) const;

 private:
  std::vector<std::string> robot_names_;
  std::vector<size_t> joint_counts_;
  std::vector<std::string> names_;
};

}  // namespace kautham
