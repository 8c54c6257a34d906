#pragma once
// The monitor port's scene graph (protocol.md 10), in the real server's shape: nested
// (nd TRF (SLT <16 column-major numbers>) ...) nodes down to the meshes, whole (RSG) when the
// structure changes and as partial updates (RDS) in between that repeat every node in the same
// order and give an SLT only to those that moved. That shape is what our monitor client reads
// for ground truth (ball mesh under its transform, robot meshes two levels under the body).
#include <Eigen/Core>

#include <string>
#include <vector>

#include "server_bridge/percept/play_mode.hpp"
#include "server_bridge/robot/robot_model.hpp"
#include "server_bridge/standin/physics/physics_world.hpp"

namespace ssl::standin {

struct SceneRobot {
  server_bridge::Side side = server_bridge::Side::kUnknown;
  int unum = 0;
  const server_bridge::RobotModel* model = nullptr;
  std::vector<BodyPose> bodies;  // as model->bodies
};

struct SceneSnapshot {
  Eigen::Vector3d ball_m = Eigen::Vector3d::Zero();
  std::vector<SceneRobot> robots;
};

class SceneGraphWriter {
 public:
  // Appends "(RSG 0 1)(...)" or "(RDS 0 1)(...)". A full graph is written when `full` is set or
  // when the robots differ in number, team or uniform from the last graph written.
  void write(const SceneSnapshot& scene, bool full, std::string& out);

 private:
  struct Node;
  std::vector<Node> build(const SceneSnapshot& scene) const;
  std::vector<Eigen::Matrix4d> last_transforms_;
  std::string last_structure_;
};

}  // namespace ssl::standin
