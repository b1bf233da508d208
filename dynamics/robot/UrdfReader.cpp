#include "dynamics/robot/UrdfReader.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <memory>
#include <mutex>
#include <new>
#include <sstream>
#include <stdexcept>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include <console_bridge/console.h>
#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

namespace dynamics {
namespace {

constexpr int kMaxNesting = 256;  // URDF needs ~5 levels; TinyXML's parser recurses per level

[[noreturn]] void fail(const std::string& source, const std::string& element, const std::string& what) {
  throw std::invalid_argument(source + ": " + element + ": " + what);
}

std::string describe(const char* kind, const std::string& name, int line) {
  return std::string(kind) + " '" + name + "' (line " + std::to_string(line) + ")";
}

// The shortest of 15 or 17 significant digits that reads back as v ("-0.1", not "-0.10000000000000001").
std::string number(double v) {
  for (int digits : {15, 17}) {
    std::ostringstream s;
    s.precision(digits);
    s << v;
    if (digits == 17 || std::stod(s.str()) == v) return s.str();
  }
  return "";
}

// ---- The file's outline, read with TinyXML (urdfdom's maps are sorted by name) ---------------

struct OutlineLink {
  std::string name;
  int line = 0;
  int parentJoint = -1;  // index into Outline::joints, -1: none (the root)
};

struct OutlineJoint {
  std::string name;
  std::string type;
  std::string parent, child;  // link names
  int line = 0;
  int parentLink = -1, childLink = -1;  // indices into Outline::links
};

struct Outline {
  std::string robotName;
  std::vector<OutlineLink> links;    // file order
  std::vector<OutlineJoint> joints;  // file order
  int root = -1;
};

// Refuses nesting deeper than kMaxNesting before TinyXML's recursive parser sees it (a stack
// overflow otherwise). A coarse scan: comments, CDATA, declarations and quoted attribute values
// are skipped; anything malformed is left for TinyXML to report.
void checkNesting(const std::string& xml, const std::string& source) {
  int depth = 0;
  size_t i = 0;
  const size_t n = xml.size();
  const auto skipPast = [&](const char* end) {
    const size_t at = xml.find(end, i);
    i = at == std::string::npos ? n : at + std::char_traits<char>::length(end);
  };
  while (i < n) {
    if (xml[i] != '<') {
      ++i;
      continue;
    }
    if (xml.compare(i, 4, "<!--") == 0) {
      skipPast("-->");
    } else if (xml.compare(i, 9, "<![CDATA[") == 0) {
      skipPast("]]>");
    } else if (xml.compare(i, 2, "<?") == 0) {
      skipPast("?>");
    } else if (xml.compare(i, 2, "<!") == 0) {
      skipPast(">");
    } else if (xml.compare(i, 2, "</") == 0) {
      --depth;
      skipPast(">");
    } else {
      // A start tag: find its '>' outside quotes; "/>" closes it at once.
      char quote = 0;
      size_t j = i + 1;
      for (; j < n; ++j) {
        const char c = xml[j];
        if (quote) {
          if (c == quote) quote = 0;
        } else if (c == '"' || c == '\'') {
          quote = c;
        } else if (c == '>') {
          break;
        }
      }
      if (j >= n) return;  // unterminated: TinyXML says so
      if (xml[j - 1] != '/' && ++depth > kMaxNesting)
        fail(source, "line " + std::to_string(1 + std::count(xml.begin(), xml.begin() + static_cast<long>(i), '\n')),
             "elements nested deeper than " + std::to_string(kMaxNesting) + "; expected a URDF document");
      i = j + 1;
    }
  }
}

const char* attribute(const TiXmlElement* e, const char* name) { return e ? e->Attribute(name) : nullptr; }

// The offset of the first byte that does not start or continue a well-formed UTF-8 sequence, or
// npos. TinyXML (2.6.2, also inside urdfdom) steps over a multi-byte character by its lead byte's
// length without looking at the bytes: a truncated sequence at the end of the text made it read
// past the buffer (heap-buffer-overflow found by fuzz_urdf), so such text never reaches it.
size_t firstInvalidUtf8(const std::string& text) {
  const auto* b = reinterpret_cast<const unsigned char*>(text.data());
  const size_t n = text.size();
  for (size_t i = 0; i < n;) {
    const unsigned char c = b[i];
    size_t len = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xE ? 3 : (c >> 3) == 0x1E ? 4 : 0;
    if (len == 0 || (len == 2 && c < 0xC2) || (len == 4 && c > 0xF4) || i + len > n) return i;
    for (size_t k = 1; k < len; ++k)
      if ((b[i + k] & 0xC0) != 0x80) return i;
    i += len;
  }
  return std::string::npos;
}

// The line of the first element name, attribute or text of the parsed document that contains
// '%' (comments, the declaration and unknown nodes are skipped: urdfdom never quotes them), or 0.
int firstPercentLine(const TiXmlDocument& doc) {
  auto hasPercent = [](const char* text) { return text != nullptr && std::strchr(text, '%') != nullptr; };
  const TiXmlNode* node = doc.FirstChild();
  while (node) {
    if (const TiXmlElement* e = node->ToElement()) {
      if (hasPercent(e->Value())) return e->Row();
      for (const TiXmlAttribute* a = e->FirstAttribute(); a; a = a->Next())
        if (hasPercent(a->Name()) || hasPercent(a->Value())) return e->Row();
    } else if (const TiXmlText* t = node->ToText()) {
      if (hasPercent(t->Value())) return t->Row();
    }
    // Depth first: the first child, else the next sibling of the nearest ancestor that has one.
    if (node->ToElement() && node->FirstChild()) {
      node = node->FirstChild();
      continue;
    }
    while (node && !node->NextSibling()) node = node->Parent();
    if (node) node = node->NextSibling();
  }
  return 0;
}

Outline readOutline(const std::string& xml, const std::string& source) {
  if (xml.find_first_not_of(" \t\r\n") == std::string::npos)
    fail(source, "file", "empty; expected a URDF <robot> document");
  if (xml.find('\0') != std::string::npos)
    fail(source, "file", "contains a NUL byte at offset " + std::to_string(xml.find('\0')) + "; expected XML text");
  if (const size_t bad = firstInvalidUtf8(xml); bad != std::string::npos)
    fail(source, "file", "is not valid UTF-8 at offset " + std::to_string(bad) + "; expected XML text (UTF-8)");
  checkNesting(xml, source);

  TiXmlDocument doc;
  doc.Parse(xml.c_str());  // as urdfdom parses it
  if (doc.Error())
    fail(source, doc.ErrorRow() > 0 ? "line " + std::to_string(doc.ErrorRow()) : std::string("file"),
         std::string("not well-formed XML (") + doc.ErrorDesc() + "); expected a URDF <robot> document");
  // urdfdom 3.0 hands some of its error messages, which quote the file's names and values, to
  // console_bridge as printf formats: a '%' there makes vsnprintf read arguments that were never
  // passed (found by fuzz_urdf: a crash inside urdf::parseURDF). No element, attribute or text
  // with '%' reaches it (comments may hold one: urdfdom never quotes them).
  if (const int line = firstPercentLine(doc); line > 0)
    fail(source, "line " + std::to_string(line),
         "contains '%', which urdfdom would read as a printf format in its error messages; expected a "
         "URDF without '%' in its names and values (spelled out, not percent-encoded)");
  const TiXmlElement* robot = doc.FirstChildElement("robot");
  if (!robot) fail(source, "file", "no <robot> element; expected a URDF document");

  Outline out;
  const char* robotName = robot->Attribute("name");
  out.robotName = robotName ? robotName : "";
  std::map<std::string, int> linkIndex;
  for (const TiXmlElement* e = robot->FirstChildElement("link"); e; e = e->NextSiblingElement("link")) {
    const char* name = e->Attribute("name");
    if (!name) fail(source, "link (line " + std::to_string(e->Row()) + ")", "no name attribute; expected <link name=\"...\">");
    const auto [it, inserted] = linkIndex.emplace(name, static_cast<int>(out.links.size()));
    if (!inserted)
      fail(source, describe("link", name, e->Row()),
           "defined twice (first at line " + std::to_string(out.links[static_cast<size_t>(it->second)].line) +
               "); expected unique link names");
    out.links.push_back({name, e->Row(), -1});
  }
  if (out.links.empty()) fail(source, "robot", "no <link> elements; expected at least a root link and one moving link");

  std::map<std::string, int> jointIndex;
  for (const TiXmlElement* e = robot->FirstChildElement("joint"); e; e = e->NextSiblingElement("joint")) {
    const char* name = e->Attribute("name");
    if (!name) fail(source, "joint (line " + std::to_string(e->Row()) + ")", "no name attribute; expected <joint name=\"...\">");
    OutlineJoint j;
    j.name = name;
    j.line = e->Row();
    const std::string where = describe("joint", j.name, j.line);
    const auto [it, inserted] = jointIndex.emplace(j.name, static_cast<int>(out.joints.size()));
    if (!inserted)
      fail(source, where,
           "defined twice (first at line " + std::to_string(out.joints[static_cast<size_t>(it->second)].line) +
               "); expected unique joint names");
    const char* type = e->Attribute("type");
    j.type = type ? type : "";
    if (j.type == "floating" || j.type == "planar")
      fail(source, where, "type '" + j.type + "' is not supported; lpctl models fixed-base robots (revolute, continuous, prismatic, fixed joints)");
    if (j.type != "revolute" && j.type != "continuous" && j.type != "prismatic" && j.type != "fixed")
      fail(source, where, (type ? "unknown type '" + j.type + "'" : std::string("no type attribute")) +
                              "; expected revolute, continuous, prismatic or fixed");
    if ((j.type == "revolute" || j.type == "prismatic") && !e->FirstChildElement("limit"))
      fail(source, where, "a " + j.type + " joint needs a <limit> (effort, velocity; lower, upper); expected one as URDF requires");
    if (j.type != "fixed" && e->FirstChildElement("mimic"))
      fail(source, where, "<mimic> (a joint coupled to another) is not supported; expected independent joints");
    const char* parent = attribute(e->FirstChildElement("parent"), "link");
    const char* child = attribute(e->FirstChildElement("child"), "link");
    if (!parent) fail(source, where, "no <parent link=\"...\"/>; expected the link it hangs from");
    if (!child) fail(source, where, "no <child link=\"...\"/>; expected the link it moves");
    j.parent = parent;
    j.child = child;
    const auto p = linkIndex.find(j.parent);
    const auto c = linkIndex.find(j.child);
    if (p == linkIndex.end()) fail(source, where, "parent link '" + j.parent + "' is not defined; expected a <link> of that name");
    if (c == linkIndex.end()) fail(source, where, "child link '" + j.child + "' is not defined; expected a <link> of that name");
    j.parentLink = p->second;
    j.childLink = c->second;
    if (j.parentLink == j.childLink) fail(source, where, "joins link '" + j.child + "' to itself (a loop); expected a tree");
    OutlineLink& childLink = out.links[static_cast<size_t>(j.childLink)];
    if (childLink.parentJoint >= 0)
      fail(source, describe("link", childLink.name, childLink.line),
           "has two parents (joints '" + out.joints[static_cast<size_t>(childLink.parentJoint)].name + "' and '" + j.name +
               "'), a loop; expected a tree (closed chains are not supported)");
    childLink.parentJoint = static_cast<int>(out.joints.size());
    out.joints.push_back(std::move(j));
  }

  for (size_t l = 0; l < out.links.size(); ++l) {
    if (out.links[l].parentJoint >= 0) continue;
    if (out.root >= 0)
      fail(source, describe("link", out.links[l].name, out.links[l].line),
           "is a second root beside '" + out.links[static_cast<size_t>(out.root)].name +
               "' (no joint has it as child); expected one tree with a single root link");
    out.root = static_cast<int>(l);
  }
  if (out.root < 0) fail(source, "robot", "every link has a parent joint, so the joints form a loop; expected a tree with one root link");
  // Every link but the root has exactly one parent: a link not reached from the root is on a loop.
  std::vector<bool> reached(out.links.size(), false);
  reached[static_cast<size_t>(out.root)] = true;
  for (bool grew = true; grew;) {
    grew = false;
    for (const OutlineJoint& j : out.joints)
      if (reached[static_cast<size_t>(j.parentLink)] && !reached[static_cast<size_t>(j.childLink)])
        reached[static_cast<size_t>(j.childLink)] = grew = true;
  }
  for (size_t l = 0; l < out.links.size(); ++l)
    if (!reached[l])
      fail(source, describe("link", out.links[l].name, out.links[l].line),
           "is on a loop of joints, not reachable from the root '" + out.links[static_cast<size_t>(out.root)].name +
               "'; expected a tree");
  return out;
}

// ---- urdfdom, with its console_bridge output captured ------------------------------------------

class CapturedLog : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR && messages_.size() < 3) messages_.push_back(text);
  }
  bool empty() const { return messages_.empty(); }
  // The first messages (urdfdom logs the cause first, then each enclosing element), one line.
  std::string summary() const {
    std::string s;
    for (const std::string& m : messages_) {
      if (!s.empty()) s += "; ";
      for (char c : m) s += (c == '\n' || c == '\r') ? ' ' : c;
    }
    return s.empty() ? "no message" : s;
  }

 private:
  std::vector<std::string> messages_;
};

urdf::ModelInterfaceSharedPtr parseWithUrdfdom(const std::string& xml, const std::string& source) {
  static std::mutex consoleMutex;  // console_bridge's handler is process-global
  CapturedLog captured;
  urdf::ModelInterfaceSharedPtr model;
  {
    const std::lock_guard<std::mutex> lock(consoleMutex);
    console_bridge::useOutputHandler(&captured);
    try {
      model = urdf::parseURDF(xml);
    } catch (const std::bad_alloc&) {
      console_bridge::restorePreviousOutputHandler();
      throw;
    } catch (const std::exception& e) {
      console_bridge::restorePreviousOutputHandler();
      fail(source, "robot", std::string("rejected by urdfdom: ") + e.what());
    }
    console_bridge::restorePreviousOutputHandler();
  }
  // urdfdom 3.0.1 logs some errors and still returns a model (a <mass value="nan"> leaves the
  // link with mass 0): any error it logs refuses the file.
  if (!model || !captured.empty()) fail(source, "robot", "rejected by urdfdom: " + captured.summary());
  return model;
}

// ---- Values ----------------------------------------------------------------------------------

bool finite(const urdf::Vector3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

Eigen::Isometry3d toIsometry(const urdf::Pose& pose, const std::string& source, const std::string& element,
                             const char* what) {
  const urdf::Rotation& r = pose.rotation;
  const Eigen::Quaterniond q(r.w, r.x, r.y, r.z);
  if (!finite(pose.position) || !q.coeffs().allFinite() || !(std::abs(q.norm() - 1) < 1e-6))
    fail(source, element, std::string(what) + " has a non-finite number; expected finite xyz and rpy");
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = q.normalized().toRotationMatrix();  // urdfdom's quaternion of rpy: Rz(y)·Ry(p)·Rx(r)
  X.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  return X;
}

// A link's mass properties in its own frame: mass, centre of mass, central inertia in link axes.
struct LinkMass {
  double mass = 0.0;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
};

LinkMass linkMass(const urdf::Link& link, const std::string& source, const std::string& where) {
  LinkMass out;
  if (!link.inertial) return out;
  const urdf::Inertial& in = *link.inertial;
  const Eigen::Isometry3d X_LC = toIsometry(in.origin, source, where, "<inertial><origin>");
  if (!std::isfinite(in.mass)) fail(source, where, "mass " + number(in.mass) + " is not finite; expected a mass ≥ 0 kg");
  if (in.mass < 0) fail(source, where, "mass " + number(in.mass) + " kg is negative; expected a mass ≥ 0 kg");
  Eigen::Matrix3d I_C;
  I_C << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
  if (!I_C.allFinite()) fail(source, where, "<inertia> has a non-finite entry; expected finite ixx..izz in kg·m²");
  if (in.mass == 0) return out;  // a massless frame: its inertia (if any) is ignored

  // Principal moments λ0 ≤ λ1 ≤ λ2: a rigid body has λ0 ≥ 0 and λ0 + λ1 ≥ λ2.
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(I_C, Eigen::EigenvaluesOnly);
  const Eigen::Vector3d lambda = eig.eigenvalues();
  const double tol = kInertiaRelativeTolerance * std::abs(I_C.trace());
  const std::string moments = "principal moments " + number(lambda[0]) + ", " + number(lambda[1]) + ", " + number(lambda[2]) + " kg·m²";
  if (lambda[0] < -tol)
    fail(source, where, "<inertia> is not positive semidefinite (" + moments + "); expected a rigid body's inertia about its centre of mass");
  if (lambda[0] + lambda[1] < lambda[2] - tol)
    fail(source, where, "<inertia> breaks the triangle inequality (" + moments +
                            ": the two smaller sum to less than the largest); expected a rigid body's inertia");
  out.mass = in.mass;
  out.com = X_LC.translation();
  out.inertia = X_LC.linear() * I_C * X_LC.linear().transpose();  // R I Rᵀ: into the link's axes
  return out;
}

void setLimits(RobotJoint& joint, const urdf::Joint& j, const std::string& source, const std::string& where) {
  if (j.dynamics) {
    if (!std::isfinite(j.dynamics->damping) || !std::isfinite(j.dynamics->friction))
      fail(source, where, "<dynamics> has a non-finite number; expected finite damping and friction");
    if (j.dynamics->damping < 0)
      fail(source, where, "damping " + number(j.dynamics->damping) + " is negative; expected a viscous damping ≥ 0");
    joint.damping = j.dynamics->damping;
  }
  if (!j.limits) {
    if (joint.type != RobotJointType::kContinuous)  // urdfdom requires it; readOutline checked
      fail(source, where, "no <limit>; expected one");
    return;
  }
  const urdf::JointLimits& l = *j.limits;
  if (!std::isfinite(l.lower) || !std::isfinite(l.upper) || !std::isfinite(l.effort) || !std::isfinite(l.velocity))
    fail(source, where, "<limit> has a non-finite number; expected finite lower, upper, effort, velocity");
  if (l.effort < 0) fail(source, where, "effort limit " + number(l.effort) + " is negative; expected ≥ 0 (0: unactuated)");
  if (l.velocity < 0) fail(source, where, "velocity limit " + number(l.velocity) + " is negative; expected ≥ 0 (0: no bound)");
  joint.limits.effort = l.effort;
  if (l.velocity > 0) joint.limits.velocity = l.velocity;
  if (joint.type == RobotJointType::kContinuous) return;  // no position bound, whatever lower/upper say
  if (l.lower > l.upper)
    fail(source, where, "lower limit " + number(l.lower) + " is above upper limit " + number(l.upper) + "; expected lower ≤ upper");
  if (l.lower == l.upper) {
    if (l.lower != 0)
      fail(source, where, "lower == upper == " + number(l.lower) + " leaves no motion; expected lower < upper (or a fixed joint)");
    return;  // both 0 (URDF's default): no position bound
  }
  joint.limits.lower = l.lower;
  joint.limits.upper = l.upper;
}

RobotDescription build(const Outline& outline, const urdf::ModelInterface& model, const std::string& source) {
  RobotDescription d;
  d.name = outline.robotName;
  d.source = source;
  d.rootLink = outline.links[static_cast<size_t>(outline.root)].name;

  // Movable joints, file order: body b is the child of joint b.
  std::vector<int> bodyOfJoint(outline.joints.size(), -1);  // outline joint -> body (-1: fixed)
  std::vector<int> jointOfBody;                              // body -> outline joint
  std::vector<urdf::JointConstSharedPtr> urdfJoints(outline.joints.size());
  for (size_t k = 0; k < outline.joints.size(); ++k) {
    const OutlineJoint& oj = outline.joints[k];
    const std::string where = describe("joint", oj.name, oj.line);
    urdfJoints[k] = model.getJoint(oj.name);
    if (!urdfJoints[k]) fail(source, where, "missing from urdfdom's model; expected urdfdom to read it");
    if (oj.type == "fixed") continue;
    bodyOfJoint[k] = static_cast<int>(d.joints.size());
    jointOfBody.push_back(static_cast<int>(k));
    d.joints.emplace_back();
  }
  if (d.joints.empty())
    fail(source, "robot", "no movable joint; expected at least one revolute, continuous or prismatic joint");
  d.bodies.resize(d.joints.size());

  // Links from the root outwards (a link's parent before it): body and pose on the body.
  std::vector<int> linkBody(outline.links.size(), -1);
  std::vector<Eigen::Isometry3d> X_BL(outline.links.size(), Eigen::Isometry3d::Identity());
  std::vector<int> order{outline.root};
  for (size_t at = 0; at < order.size(); ++at)
    for (size_t k = 0; k < outline.joints.size(); ++k)
      if (outline.joints[k].parentLink == order[at]) order.push_back(outline.joints[k].childLink);

  for (size_t at = 1; at < order.size(); ++at) {
    const size_t l = static_cast<size_t>(order[at]);
    const size_t k = static_cast<size_t>(outline.links[l].parentJoint);
    const OutlineJoint& oj = outline.joints[k];
    const urdf::Joint& uj = *urdfJoints[k];
    const std::string where = describe("joint", oj.name, oj.line);
    const size_t p = static_cast<size_t>(oj.parentLink);
    const Eigen::Isometry3d X_PJ = X_BL[p] * toIsometry(uj.parent_to_joint_origin_transform, source, where, "<origin>");
    if (bodyOfJoint[k] < 0) {  // fixed: the child link is welded to the parent's body
      linkBody[l] = linkBody[p];
      X_BL[l] = X_PJ;
      continue;
    }
    RobotJoint& joint = d.joints[static_cast<size_t>(bodyOfJoint[k])];
    joint.name = oj.name;
    joint.type = oj.type == "revolute"     ? RobotJointType::kRevolute
                 : oj.type == "continuous" ? RobotJointType::kContinuous
                                           : RobotJointType::kPrismatic;
    joint.parentBody = linkBody[p];
    joint.X_PJ = X_PJ;
    joint.childLink = outline.links[l].name;
    const Eigen::Vector3d axis(uj.axis.x, uj.axis.y, uj.axis.z);
    if (!axis.allFinite()) fail(source, where, "<axis> has a non-finite number; expected a finite nonzero xyz");
    const double scale = axis.cwiseAbs().maxCoeff();  // scaled first: tiny axes do not underflow
    if (scale == 0) fail(source, where, "<axis> is zero; expected a nonzero direction (it is normalised)");
    joint.axis = (axis / scale).normalized();
    setLimits(joint, uj, source, where);
    linkBody[l] = bodyOfJoint[k];
    X_BL[l] = Eigen::Isometry3d::Identity();
  }

  // Frames (file order) and each body's merged mass properties.
  std::vector<std::vector<LinkMass>> parts(d.bodies.size());
  for (size_t l = 0; l < outline.links.size(); ++l) {
    const OutlineLink& ol = outline.links[l];
    const std::string where = describe("link", ol.name, ol.line);
    RobotFrame f;
    f.name = ol.name;
    f.body = linkBody[l];
    f.X_BF = X_BL[l];
    f.parentFrame = ol.parentJoint < 0 ? -1 : outline.joints[static_cast<size_t>(ol.parentJoint)].parentLink;
    d.frames.push_back(f);
    const urdf::LinkConstSharedPtr link = model.getLink(ol.name);
    if (!link) fail(source, where, "missing from urdfdom's model; expected urdfdom to read it");
    const LinkMass m = linkMass(*link, source, where);  // validated even on the ground
    if (f.body < 0 || m.mass == 0) continue;
    LinkMass inBody;
    inBody.mass = m.mass;
    inBody.com = f.X_BF * m.com;
    inBody.inertia = f.X_BF.linear() * m.inertia * f.X_BF.linear().transpose();
    parts[static_cast<size_t>(f.body)].push_back(inBody);
  }
  for (size_t b = 0; b < parts.size(); ++b) {
    RobotBody& body = d.bodies[b];
    for (const LinkMass& m : parts[b]) {
      body.mass += m.mass;
      body.com += m.mass * m.com;
    }
    if (body.mass == 0) continue;
    body.com /= body.mass;
    for (const LinkMass& m : parts[b]) {  // parallel axis theorem to the merged centre
      const Eigen::Vector3d r = m.com - body.com;
      body.inertiaAboutCom += m.inertia + m.mass * (r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose());
    }
    body.inertiaAboutCom = (0.5 * (body.inertiaAboutCom + body.inertiaAboutCom.transpose())).eval();
  }

  // A movable joint must carry mass somewhere beyond it, or the mass matrix is singular.
  std::vector<double> subtreeMass(d.bodies.size(), 0.0);
  for (size_t b = 0; b < d.bodies.size(); ++b)
    for (int a = static_cast<int>(b); a >= 0; a = d.joints[static_cast<size_t>(a)].parentBody)
      subtreeMass[static_cast<size_t>(a)] += d.bodies[b].mass;
  for (size_t b = 0; b < d.bodies.size(); ++b)
    if (!(subtreeMass[b] > 0)) {
      const OutlineJoint& oj = outline.joints[static_cast<size_t>(jointOfBody[b])];
      fail(source, describe("joint", oj.name, oj.line),
           "moves only massless links (child '" + oj.child +
               "' and everything beyond it), so the mass matrix would be singular; expected a positive <inertial> mass beyond it");
    }
  return d;
}

}  // namespace

RobotDescription readUrdfText(const std::string& xml, const std::string& sourceName) {
  const Outline outline = readOutline(xml, sourceName);
  const urdf::ModelInterfaceSharedPtr model = parseWithUrdfdom(xml, sourceName);
  return build(outline, *model, sourceName);
}

RobotDescription readUrdfFile(const std::string& path) {
  std::error_code ec;
  const std::filesystem::file_status st = std::filesystem::status(path, ec);
  if (std::filesystem::is_directory(st)) fail(path, "file", "is a directory; expected a URDF file");
  // A device never ends (/dev/zero was read for ever, the memory growing); a pipe does.
  if (std::filesystem::is_character_file(st) || std::filesystem::is_block_file(st) || std::filesystem::is_socket(st))
    fail(path, "file", "is a device; expected a URDF file");
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, "file", std::string("cannot be opened (") + std::strerror(errno) + "); expected a readable URDF file");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) fail(path, "file", "cannot be read; expected a readable URDF file");
  return readUrdfText(text, path);
}

}  // namespace dynamics
