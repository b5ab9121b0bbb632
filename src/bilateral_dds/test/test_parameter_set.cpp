// ParameterSet without DDS: the answers of the six rcl_interfaces parameter services as rclcpp's
// parameter service gives them (list with prefixes and depth, get of an undeclared name as
// NOT_SET, describe, types), and a set checked for declaration, read-only and type, then offered
// to the node's apply function, which may refuse it; an atomic set is all or none.
#include <gtest/gtest.h>

#include "bilateral_dds/parameter_set.hpp"

namespace bd = bilateral::dds;
namespace PT = rcl_interfaces::msg::ParameterType_Constants;
using rcl_interfaces::msg::Parameter;
using rcl_interfaces::msg::ParameterValue;

namespace {
ParameterValue dbl(double x) {
  ParameterValue v;
  v.type(PT::PARAMETER_DOUBLE);
  v.double_value(x);
  return v;
}
ParameterValue integer(int64_t x) {
  ParameterValue v;
  v.type(PT::PARAMETER_INTEGER);
  v.integer_value(x);
  return v;
}
bd::ParameterDecl decl(const std::string& name, ParameterValue v, bool read_only) {
  bd::ParameterDecl d;
  d.descriptor.name(name);
  d.descriptor.type(v.type());
  d.descriptor.read_only(read_only);
  d.value = v;
  return d;
}
Parameter param(const std::string& name, ParameterValue v) {
  Parameter p;
  p.name(name);
  p.value(v);
  return p;
}
struct Fixture {
  std::vector<std::string> applied;
  bd::ParameterSet set;
  Fixture()
      : set({decl("r_max", dbl(0.6), false), decl("rate_hz", dbl(50), true), decl("model.drag", dbl(0.3), false),
             decl("model.mass.total", dbl(0.4), false), decl("levels", integer(12), false)},
            [this](const std::vector<Parameter>& ps) -> std::string {
              for (const auto& p : ps)
                if (p.value().type() == PT::PARAMETER_DOUBLE && p.value().double_value() > 10) return "must be <= 10";
              for (const auto& p : ps) applied.push_back(p.name());
              return "";
            }) {}
};
}  // namespace

TEST(ParameterSet, ListsWithPrefixesAndDepthAsRclcppDoes) {
  Fixture f;
  rcl_interfaces::srv::ListParameters_Request all;
  EXPECT_EQ(f.set.list(all).result().names(),
            (std::vector<std::string>{"levels", "model.drag", "model.mass.total", "r_max", "rate_hz"}));
  EXPECT_EQ(f.set.list(all).result().prefixes(), (std::vector<std::string>{"model", "model.mass"}));
  rcl_interfaces::srv::ListParameters_Request model;
  model.prefixes({"model"});
  model.depth(2);  // rclcpp counts the separators after the prefix: ".drag" has 1 < 2, ".mass.total" 2
  EXPECT_EQ(f.set.list(model).result().names(), (std::vector<std::string>{"model.drag"}));
  model.depth(1);
  EXPECT_TRUE(f.set.list(model).result().names().empty()) << "rclcpp: nothing below model at depth 1";
  model.depth(0);
  EXPECT_EQ(f.set.list(model).result().names().size(), 2u) << "depth 0: recursive";
}

// rclcpp's parameter service answers a request that names an undeclared parameter with empty
// lists (its get_parameters throws ParameterNotDeclaredException and the service returns
// nothing), so `ros2 param get` reports the parameter as not set.
TEST(ParameterSet, GetDescribeAndTypesAnswerDeclaredNamesAndNothingForAnUndeclaredOne) {
  Fixture f;
  rcl_interfaces::srv::GetParameters_Request get;
  get.names({"r_max", "levels"});
  const auto values = f.set.get(get).values();
  ASSERT_EQ(values.size(), 2u);
  EXPECT_EQ(values[0].double_value(), 0.6);
  EXPECT_EQ(values[1].integer_value(), 12);
  get.names({"r_max", "nosuch"});
  EXPECT_TRUE(f.set.get(get).values().empty());
  rcl_interfaces::srv::GetParameterTypes_Request types;
  types.names({"levels", "r_max"});
  EXPECT_EQ(f.set.types(types).types(), (std::vector<uint8_t>{PT::PARAMETER_INTEGER, PT::PARAMETER_DOUBLE}));
  types.names({"levels", "nosuch"});
  EXPECT_TRUE(f.set.types(types).types().empty());
  rcl_interfaces::srv::DescribeParameters_Request describe;
  describe.names({"rate_hz"});
  EXPECT_TRUE(f.set.describe(describe).descriptors()[0].read_only());
}

TEST(ParameterSet, ASetIsCheckedThenOfferedToTheNodeWhichMayRefuseItWithItsReason) {
  Fixture f;
  rcl_interfaces::srv::SetParameters_Request req;
  req.parameters({param("r_max", dbl(0.4)), param("rate_hz", dbl(20)), param("nosuch", dbl(1)),
                  param("levels", dbl(3.5)), param("r_max", dbl(50)), param("model.drag", integer(1))});
  std::vector<Parameter> changed;
  const auto results = f.set.set(req, &changed).results();
  ASSERT_EQ(results.size(), 6u);
  EXPECT_TRUE(results[0].successful());
  EXPECT_FALSE(results[1].successful());
  EXPECT_NE(results[1].reason().find("read-only"), std::string::npos) << results[1].reason();
  EXPECT_NE(results[2].reason().find("not declared"), std::string::npos) << results[2].reason();
  EXPECT_NE(results[3].reason().find("of type integer, not double"), std::string::npos) << results[3].reason();
  EXPECT_EQ(results[4].reason(), "must be <= 10") << "the node's own reason";
  EXPECT_TRUE(results[5].successful()) << "an integer for a double parameter is that double";
  ASSERT_EQ(changed.size(), 2u);
  rcl_interfaces::srv::GetParameters_Request get;
  get.names({"r_max", "model.drag"});
  EXPECT_EQ(f.set.get(get).values()[0].double_value(), 0.4) << "accepted: changed";
  EXPECT_EQ(f.set.get(get).values()[1].double_value(), 1.0);
  EXPECT_EQ(f.applied, (std::vector<std::string>{"r_max", "model.drag"})) << "refused ones never reach the node";
}

TEST(ParameterSet, AnAtomicSetIsAllOrNone) {
  Fixture f;
  rcl_interfaces::srv::SetParametersAtomically_Request req;
  req.parameters({param("r_max", dbl(0.4)), param("model.drag", dbl(50))});
  std::vector<Parameter> changed;
  EXPECT_FALSE(f.set.set_atomically(req, &changed).result().successful());
  EXPECT_TRUE(changed.empty());
  rcl_interfaces::srv::GetParameters_Request get;
  get.names({"r_max"});
  EXPECT_EQ(f.set.get(get).values()[0].double_value(), 0.6) << "nothing changed";
  EXPECT_TRUE(f.applied.empty());
}
