#include <gtest/gtest.h>

#include "scene/registry.hpp"
#include "scene/systems.hpp"

namespace airclay {
namespace {

struct Position {
  int x = 0;
};
struct Velocity {
  int dx = 0;
};

TEST(Registry, ComponentsAreTypedAndPerEntity) {
  Registry r;
  const Entity a = r.create(), b = r.create();
  r.emplace(a, Position{1});
  r.emplace(b, Position{2});
  r.emplace(b, Velocity{5});
  EXPECT_EQ(r.get<Position>(a)->x, 1);
  EXPECT_EQ(r.get<Velocity>(a), nullptr);
  EXPECT_TRUE(r.has<Velocity>(b));
  EXPECT_EQ((r.view<Position, Velocity>()), std::vector<Entity>{b});
  EXPECT_EQ(r.view<Position>().size(), 2u);
}

TEST(Registry, DestroyRemovesAllComponentsAndReviveKeepsTheId) {
  Registry r;
  const Entity a = r.create();
  r.emplace(a, Position{1});
  r.destroy(a);
  EXPECT_FALSE(r.alive(a));
  EXPECT_FALSE(r.has<Position>(a));
  const Entity b = r.create();
  EXPECT_NE(a, b) << "ids are never reused";
  r.revive(a);
  EXPECT_TRUE(r.alive(a));
}

TEST(Registry, RemovalKeepsOtherEntitiesIntact) {
  Registry r;
  std::vector<Entity> es;
  for (int i = 0; i < 10; ++i) {
    es.push_back(r.create());
    r.emplace(es.back(), Position{i});
  }
  r.remove<Position>(es[3]);
  r.remove<Position>(es[0]);
  for (int i = 0; i < 10; ++i) {
    if (i == 0 || i == 3) EXPECT_FALSE(r.has<Position>(es[i]));
    else EXPECT_EQ(r.get<Position>(es[i])->x, i);
  }
}

TEST(Registry, CopyIsDeep) {
  Registry r;
  const Entity a = r.create();
  r.emplace(a, Position{1});
  Registry copy = r;
  copy.get<Position>(a)->x = 9;
  EXPECT_EQ(r.get<Position>(a)->x, 1);
}

TEST(SystemSchedule, RunsInRegistrationOrder) {
  Scene scene;
  std::string order;
  SystemSchedule s;
  s.add("input", [&](Scene&, double) { order += "i"; });
  s.add("interaction", [&](Scene&, double) { order += "x"; });
  s.add("bounds", [&](Scene&, double) { order += "b"; });
  s.run(scene, 0.016);
  s.run(scene, 0.016);
  EXPECT_EQ(order, "ixbixb");
  EXPECT_EQ(s.names(), (std::vector<std::string>{"input", "interaction", "bounds"}));
}

}  // namespace
}  // namespace airclay
