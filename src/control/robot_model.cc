#include "control/robot_model.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <mutex>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <console_bridge/console.h>
#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include "core/status.h"

namespace omniumi::control {
namespace {

using core::UserError;

// urdfdom reports through console_bridge, which prints to stderr by default. Capture the first
// error so that it becomes part of our one-line message instead.
class CaptureHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR && first_error.empty()) {
      first_error = text;
    }
  }
  std::string first_error;
};

constexpr std::uintmax_t kMaxUrdfBytes = 64u << 20;
// Real robot descriptions nest a handful of levels; TinyXML's parser walks to the document root
// for every element it opens, so 10^5 nested elements take minutes.
constexpr int kMaxXmlDepth = 64;

// The deepest element nesting of `xml` as TinyXML will see it: the parse that must not go deep
// decides what is a tag, so this tokenises as TinyXML 2.6 does. Comments end at "-->", CDATA at
// "]]>"; an element starts at '<' followed by a letter, '_' or a byte >= 127 (TinyXML's IsAlpha),
// and only there can a quoted attribute value hold '>'; anything else that starts with '<'
// ("<?xml", "<!DOCTYPE", "<?stray 'quote>") is skipped to the next '>', quotes or not.
// Self-closing tags do not nest.
int XmlDepth(const std::string& xml) {
  int depth = 0, deepest = 0;
  const auto skip_past = [&](std::size_t from, const char* end) {
    const auto e = xml.find(end, from);
    return e == std::string::npos ? xml.size() : e + std::char_traits<char>::length(end);
  };
  for (std::size_t i = xml.find('<'); i != std::string::npos && i < xml.size();
       i = xml.find('<', i)) {
    if (xml.compare(i, 4, "<!--") == 0) {
      i = skip_past(i + 4, "-->");
      continue;
    }
    if (xml.compare(i, 9, "<![CDATA[") == 0) {
      i = skip_past(i + 9, "]]>");
      continue;
    }
    const auto next = static_cast<unsigned char>(i + 1 < xml.size() ? xml[i + 1] : ' ');
    if (next == '/') {  // at the top level TinyXML skips it; below, it closes or is an error
      depth = std::max(0, depth - 1);
      i = skip_past(i + 2, ">");
      continue;
    }
    if (!(std::isalpha(next) != 0 || next == '_' || next >= 0x7f)) {
      i = skip_past(i + 1, ">");
      continue;
    }
    std::size_t e = i + 1;
    char quote = 0;
    for (; e < xml.size(); ++e) {
      const char c = xml[e];
      if (quote != 0) {
        if (c == quote) quote = 0;
      } else if (c == '"' || c == '\'') {
        quote = c;
      } else if (c == '>') {
        break;
      }
    }
    if (e >= xml.size()) break;  // an unterminated tag: TinyXML stops there too
    if (xml[e - 1] != '/') deepest = std::max(deepest, ++depth);
    i = e + 1;
  }
  return deepest;
}

std::string Num(double v) {
  std::ostringstream o;
  o << v;
  return o.str();
}

// Values urdfdom parses but does not check: masses, inertias, poses, axes and limits must be
// finite (a NaN mass would silently change g(q)), masses and principal moments >= 0.
void CheckValues(const urdf::ModelInterface& urdf, const std::string& source) {
  const auto pose_ok = [](const urdf::Pose& p) {
    return std::isfinite(p.position.x) && std::isfinite(p.position.y) &&
           std::isfinite(p.position.z) && std::isfinite(p.rotation.x) &&
           std::isfinite(p.rotation.y) && std::isfinite(p.rotation.z) &&
           std::isfinite(p.rotation.w);
  };
  for (const auto& [name, link] : urdf.links_) {
    if (!link || !link->inertial) continue;
    const urdf::Inertial& in = *link->inertial;
    const std::string where = source + ": link '" + name + "': ";
    if (!std::isfinite(in.mass) || in.mass < 0.0)
      throw UserError(where + "mass " + Num(in.mass) + " (expected a finite value >= 0)");
    for (const double v : {in.ixx, in.ixy, in.ixz, in.iyy, in.iyz, in.izz})
      if (!std::isfinite(v)) throw UserError(where + "inertia entry " + Num(v) + " is not finite");
    if (in.ixx < 0.0 || in.iyy < 0.0 || in.izz < 0.0)
      throw UserError(where + "a negative principal inertia (ixx, iyy, izz must be >= 0)");
    if (!pose_ok(in.origin)) throw UserError(where + "inertial origin is not finite");
  }
  for (const auto& [name, joint] : urdf.joints_) {
    if (!joint) continue;
    const std::string where = source + ": joint '" + name + "': ";
    if (!pose_ok(joint->parent_to_joint_origin_transform))
      throw UserError(where + "origin is not finite");
    if (!std::isfinite(joint->axis.x) || !std::isfinite(joint->axis.y) ||
        !std::isfinite(joint->axis.z))
      throw UserError(where + "axis is not finite");
    if (joint->limits) {
      const auto& l = *joint->limits;
      if (std::isnan(l.lower) || std::isnan(l.upper) || std::isnan(l.effort) ||
          std::isnan(l.velocity))
        throw UserError(where + "a limit is NaN");
    }
    if (joint->mimic &&
        (!std::isfinite(joint->mimic->multiplier) || !std::isfinite(joint->mimic->offset)))
      throw UserError(where + "mimic multiplier or offset is not finite");
  }
}

std::mutex& ParseMutex() {
  static std::mutex m;
  return m;
}

Eigen::Isometry3d ToIsometry(const urdf::Pose& p) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z)
                   .normalized()
                   .toRotationMatrix();
  T.translation() << p.position.x, p.position.y, p.position.z;
  return T;
}

SpatialInertia ToInertia(const urdf::Inertial& in) {
  SpatialInertia local;
  local.mass = in.mass;
  local.inertia << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
  return local.Transformed(ToIsometry(in.origin));
}

// Transform of a joint's child frame relative to its joint frame at joint position `x`.
Eigen::Isometry3d JointMotion(const urdf::Joint& j, double x) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  const Eigen::Vector3d axis(j.axis.x, j.axis.y, j.axis.z);
  switch (j.type) {
    case urdf::Joint::REVOLUTE:
    case urdf::Joint::CONTINUOUS:
      if (axis.norm() > 0) T.linear() = Eigen::AngleAxisd(x, axis.normalized()).toRotationMatrix();
      break;
    case urdf::Joint::PRISMATIC:
      if (axis.norm() > 0) T.translation() = x * axis.normalized();
      break;
    default:
      break;
  }
  return T;
}

bool IsMovable(const urdf::Joint& j) {
  return j.type == urdf::Joint::REVOLUTE || j.type == urdf::Joint::CONTINUOUS ||
         j.type == urdf::Joint::PRISMATIC;
}

// A joint loop (a link that is its own ancestor through <parent>/<child>) is refused before
// urdfdom sees it: urdfdom links parents to children with shared_ptrs, and when its parse then
// fails (no root link, or two) it drops the model and the loop leaks. Read with TinyXML, the
// parser urdfdom uses, so the joints seen here are the ones it would build.
void RefuseJointLoops(const std::string& xml, const std::string& source) {
  TiXmlDocument doc;
  doc.Parse(xml.c_str());
  if (doc.Error()) return;  // urdfdom reports the same parse error in its own words
  const TiXmlElement* robot = doc.FirstChildElement("robot");
  if (robot == nullptr) return;
  struct Edge {
    std::string child, joint;
  };
  std::map<std::string, std::vector<Edge>> children;  // parent link -> its joints
  for (const TiXmlElement* j = robot->FirstChildElement("joint"); j != nullptr;
       j = j->NextSiblingElement("joint")) {
    const TiXmlElement* parent = j->FirstChildElement("parent");
    const TiXmlElement* child = j->FirstChildElement("child");
    const char* parent_link = parent != nullptr ? parent->Attribute("link") : nullptr;
    const char* child_link = child != nullptr ? child->Attribute("link") : nullptr;
    if (parent_link == nullptr || child_link == nullptr) continue;  // urdfdom refuses it
    const char* name = j->Attribute("name");
    children[parent_link].push_back({child_link, name != nullptr ? name : ""});
  }
  // Depth-first over parent -> child edges, iteratively (chains may be long): an edge back to a
  // link on the current path closes a loop.
  enum class Mark { kOnPath, kDone };
  std::map<std::string, Mark> mark;
  struct Frame {
    const std::string* link;
    std::size_t next;
  };
  for (const auto& root : children) {
    if (mark.count(root.first) != 0) continue;
    std::vector<Frame> stack{{&root.first, 0}};
    mark[root.first] = Mark::kOnPath;
    while (!stack.empty()) {
      Frame& top = stack.back();
      const auto it = children.find(*top.link);
      if (it == children.end() || top.next >= it->second.size()) {
        mark[*top.link] = Mark::kDone;
        stack.pop_back();
        continue;
      }
      const Edge& edge = it->second[top.next++];
      const auto m = mark.find(edge.child);
      if (m == mark.end()) {
        mark[edge.child] = Mark::kOnPath;
        stack.push_back({&edge.child, 0});
      } else if (m->second == Mark::kOnPath) {
        throw UserError(source + ": invalid URDF: joint '" + core::PrintableText(edge.joint) +
                        "' closes a kinematic loop (link '" + core::PrintableText(edge.child) +
                        "' is its own ancestor)");
      }
    }
  }
}

}  // namespace

void SpatialInertia::Add(const SpatialInertia& other) {
  const double m = mass + other.mass;
  if (m <= 0.0) return;
  const Eigen::Vector3d c = (mass * com + other.mass * other.com) / m;
  auto shifted = [&](const SpatialInertia& s) {
    const Eigen::Vector3d d = s.com - c;
    return Eigen::Matrix3d(
        s.inertia + s.mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose()));
  };
  inertia = shifted(*this) + shifted(other);
  mass = m;
  com = c;
}

SpatialInertia SpatialInertia::Transformed(const Eigen::Isometry3d& T_parent_body) const {
  SpatialInertia out;
  out.mass = mass;
  out.com = T_parent_body * com;
  out.inertia = T_parent_body.linear() * inertia * T_parent_body.linear().transpose();
  return out;
}

double RobotModel::moving_mass() const {
  double m = 0.0;
  for (const auto& j : joints_) m += j.body.mass;
  for (const auto& b : mimic_bodies_) m += b.body.mass;
  return m;
}

RobotModel RobotModel::FromUrdfFile(const std::string& urdf_path, const std::string& base_link,
                                    const std::string& tip_link) {
  // Not a FIFO (blocks forever), a device (/dev/zero reads until memory runs out) or a directory.
  std::error_code ec;
  if (!std::filesystem::is_regular_file(urdf_path, ec))
    throw UserError(urdf_path + ": cannot open URDF file (not found or not a regular file)");
  const auto size = std::filesystem::file_size(urdf_path, ec);
  if (!ec && size > kMaxUrdfBytes)
    throw UserError(urdf_path + ": URDF file of " + std::to_string(size) + " bytes (at most " +
                    std::to_string(kMaxUrdfBytes) + ")");
  std::ifstream in(urdf_path);
  if (!in) throw UserError(urdf_path + ": cannot open URDF file");
  std::stringstream ss;
  ss << in.rdbuf();
  return FromUrdfString(ss.str(), base_link, tip_link, urdf_path);
}

RobotModel RobotModel::FromUrdfString(const std::string& xml, const std::string& base_link,
                                      const std::string& tip_link, const std::string& source) {
  const int depth = XmlDepth(xml);
  if (depth > kMaxXmlDepth)
    throw UserError(source + ": invalid URDF: elements nested " + std::to_string(depth) +
                    " deep (at most " + std::to_string(kMaxXmlDepth) + ")");
  RefuseJointLoops(xml, source);
  urdf::ModelInterfaceSharedPtr urdf;
  {
    std::lock_guard<std::mutex> lock(ParseMutex());
    CaptureHandler handler;
    console_bridge::useOutputHandler(&handler);
    urdf = urdf::parseURDF(xml);
    console_bridge::noOutputHandler();
    if (!urdf) {
      throw UserError(source + ": invalid URDF" +
                      (handler.first_error.empty() ? std::string() : ": " + handler.first_error));
    }
    // urdfdom drops an element it cannot parse (a mass of "abc": the link loses its inertial)
    // and only logs it; what it logged as an error is one here.
    if (!handler.first_error.empty())
      throw UserError(source + ": invalid URDF: " + handler.first_error);
  }
  // urdfdom holds its tree with shared_ptrs from parent to children (child_links,
  // child_joints), so a joint loop is a reference cycle that is never freed: cut the child lists
  // on the way out (the model is not used after this function).
  struct CutTree {
    urdf::ModelInterface* model;
    ~CutTree() {
      for (auto& [name, link] : model->links_) {
        if (!link) continue;
        link->child_links.clear();
        link->child_joints.clear();
      }
    }
  } cut_tree{urdf.get()};
  CheckValues(*urdf, source);
  const auto base = urdf->getLink(base_link);
  if (!base) throw UserError(source + ": no link named '" + base_link + "' (base link)");
  const auto tip = urdf->getLink(tip_link);
  if (!tip) throw UserError(source + ": no link named '" + tip_link + "' (tip link)");

  // Path of joints from base down to tip; longer than the number of links is a loop.
  std::vector<urdf::JointSharedPtr> path;
  for (auto link = tip; link->name != base_link;) {
    const auto pj = link->parent_joint;
    if (path.size() > urdf->links_.size())
      throw UserError(source + ": the joints above link '" + tip_link + "' form a kinematic loop");
    if (!pj) {
      throw UserError(source + ": link '" + tip_link + "' is not below link '" + base_link +
                      "' in the kinematic tree");
    }
    path.push_back(pj);
    link = urdf->getLink(pj->parent_link_name);
  }
  std::reverse(path.begin(), path.end());

  RobotModel model;
  model.base_link_ = base_link;
  model.tip_link_ = tip_link;

  Eigen::Isometry3d acc = Eigen::Isometry3d::Identity();
  for (const auto& j : path) {
    const Eigen::Isometry3d origin = ToIsometry(j->parent_to_joint_origin_transform);
    if (!IsMovable(*j)) {
      if (j->type != urdf::Joint::FIXED) {
        throw UserError(source + ": joint '" + j->name +
                        "' is floating or planar; only revolute, continuous, prismatic and fixed "
                        "joints can be on a chain");
      }
      acc = acc * origin;
      continue;
    }
    ChainJoint cj;
    cj.name = j->name;
    cj.child_link = j->child_link_name;
    cj.type = j->type == urdf::Joint::PRISMATIC ? JointType::kPrismatic : JointType::kRevolute;
    cj.origin = acc * origin;
    Eigen::Vector3d axis(j->axis.x, j->axis.y, j->axis.z);
    if (axis.norm() < 1e-12) throw UserError(source + ": joint '" + j->name + "' has a zero axis");
    cj.axis = axis.normalized();
    cj.lower = -std::numeric_limits<double>::infinity();
    cj.upper = std::numeric_limits<double>::infinity();
    if (j->limits && j->type != urdf::Joint::CONTINUOUS) {
      cj.lower = j->limits->lower;
      cj.upper = j->limits->upper;
      cj.limited = cj.upper > cj.lower;
      if (!cj.limited) {
        cj.lower = -std::numeric_limits<double>::infinity();
        cj.upper = std::numeric_limits<double>::infinity();
      }
    }
    if (j->limits) {
      cj.effort = j->limits->effort;
      cj.velocity = j->limits->velocity;
    }
    model.joints_.push_back(cj);
    acc = Eigen::Isometry3d::Identity();
  }
  model.tip_offset_ = acc;

  // Independent joints get their own q entry. A mimic joint follows its master: the master's
  // entry if the master is on the chain, else an entry named after the (off-chain) master with
  // the master's limits, so q always holds the URDF's actuated joint values.
  std::map<std::string, int> q_of_name;
  auto add_q = [&](const std::string& name, double lo, double hi, double effort) {
    const auto it = q_of_name.find(name);
    if (it != q_of_name.end()) return it->second;
    q_of_name[name] = model.nq_;
    model.q_names_.push_back(name);
    model.q_lower_.conservativeResize(model.nq_ + 1);
    model.q_upper_.conservativeResize(model.nq_ + 1);
    model.effort_.conservativeResize(model.nq_ + 1);
    model.q_lower_[model.nq_] = lo;
    model.q_upper_[model.nq_] = hi;
    model.effort_[model.nq_] = effort;
    return model.nq_++;
  };
  auto master_of = [&](const ChainJoint& cj) -> urdf::JointConstSharedPtr {
    const auto j = urdf->getJoint(cj.name);
    if (!j->mimic) return nullptr;
    const auto master = urdf->getJoint(j->mimic->joint_name);
    if (!master || !IsMovable(*master) || master->mimic) {
      throw UserError(source + ": joint '" + cj.name + "' mimics '" + j->mimic->joint_name +
                      "', which is not a movable, non-mimic joint");
    }
    return master;
  };
  for (auto& cj : model.joints_) {  // on-chain masters first keep base-to-tip order
    if (!master_of(cj)) cj.q_index = add_q(cj.name, cj.lower, cj.upper, cj.effort);
  }
  for (auto& cj : model.joints_) {
    const auto master = master_of(cj);
    if (!master) continue;
    const auto j = urdf->getJoint(cj.name);
    cj.multiplier = j->mimic->multiplier;
    cj.offset = j->mimic->offset;
    double lo = -std::numeric_limits<double>::infinity(), hi = -lo, effort = 0.0;
    if (master->limits && master->type != urdf::Joint::CONTINUOUS &&
        master->limits->upper > master->limits->lower) {
      lo = master->limits->lower;
      hi = master->limits->upper;
    }
    if (master->limits) effort = master->limits->effort;
    cj.q_index = add_q(master->name, lo, hi, effort);
  }

  // Lump every link that moves rigidly with each chain body. An off-chain joint that q drives
  // starts a mimic body (lumped the same way, one level deep); every other off-chain joint is
  // frozen at its zero position (mimic joints at their offset).
  const auto driven = [&](const urdf::Joint& j) -> std::pair<int, double> {  // q entry, multiplier
    if (!IsMovable(j)) return {-1, 0.0};
    if (j.mimic) {
      const auto it = q_of_name.find(j.mimic->joint_name);
      return it == q_of_name.end() ? std::pair{-1, 0.0}
                                   : std::pair{it->second, j.mimic->multiplier};
    }
    const auto it = q_of_name.find(j.name);
    return it == q_of_name.end() ? std::pair{-1, 0.0} : std::pair{it->second, 1.0};
  };
  const auto lump_below = [&](const urdf::LinkConstSharedPtr& top, const std::string& skip,
                              const std::string& where, std::vector<MimicBody>* mimics) {
    // Depth first with an explicit stack: a chain of 10^5 links must not exhaust the C stack.
    SpatialInertia lump;
    std::vector<std::pair<urdf::LinkConstSharedPtr, Eigen::Isometry3d>> todo;
    todo.emplace_back(top, Eigen::Isometry3d::Identity());
    std::size_t visited = 0;
    while (!todo.empty()) {
      const auto [link, T] = todo.back();
      todo.pop_back();
      if (++visited > urdf->links_.size())
        throw UserError(source + ": the links below joint '" + where + "' form a kinematic loop");
      if (link->inertial) lump.Add(ToInertia(*link->inertial).Transformed(T));
      for (auto it = link->child_joints.rbegin(); it != link->child_joints.rend(); ++it) {
        const auto& cj = *it;
        if (cj->name == skip) continue;
        const Eigen::Isometry3d origin = T * ToIsometry(cj->parent_to_joint_origin_transform);
        if (const auto [q_index, multiplier] = driven(*cj); mimics != nullptr && q_index >= 0) {
          MimicBody mb;
          mb.name = cj->name;
          mb.child_link = cj->child_link_name;
          mb.type =
              cj->type == urdf::Joint::PRISMATIC ? JointType::kPrismatic : JointType::kRevolute;
          mb.origin = origin;
          const Eigen::Vector3d axis(cj->axis.x, cj->axis.y, cj->axis.z);
          if (axis.norm() < 1e-12)
            throw UserError(source + ": joint '" + cj->name + "' has a zero axis");
          mb.axis = axis.normalized();
          mb.q_index = q_index;
          mb.multiplier = multiplier;
          mb.offset = cj->mimic ? cj->mimic->offset : 0.0;
          mimics->push_back(std::move(mb));
          continue;
        }
        const double x = cj->mimic ? cj->mimic->offset : 0.0;
        todo.emplace_back(urdf->getLink(cj->child_link_name), origin * JointMotion(*cj, x));
      }
    }
    return lump;
  };
  for (size_t i = 0; i < model.joints_.size(); ++i) {
    const std::string next = i + 1 < model.joints_.size() ? model.joints_[i + 1].name : "";
    std::vector<MimicBody> mimics;
    model.joints_[i].body = lump_below(urdf->getLink(model.joints_[i].child_link), next,
                                       model.joints_[i].name, &mimics);
    for (auto& mb : mimics) {
      mb.parent = static_cast<int>(i);
      mb.body = lump_below(urdf->getLink(mb.child_link), "", mb.name, nullptr);
      model.mimic_bodies_.push_back(std::move(mb));
    }
  }
  return model;
}

}  // namespace omniumi::control
