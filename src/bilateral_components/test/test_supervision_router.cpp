// The fleet's operator station (SupervisionRouter and its two node classes): the devices reach
// the supervised UAV only, a double tap and the GUI change it, a pose held is released where it
// was held, each UAV's gesture stream numbered on its own, every UAV's cue on the armband with
// the UAV's number.
#include <gtest/gtest.h>

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "bilateral_nodes/attention.hpp"
#include "bilateral_nodes/supervision_router.hpp"

namespace N = bilateral::nodes;
namespace GC = bilateral_msgs::msg::Gesture_Constants;
namespace SU = bilateral_msgs::msg::SupervisedUav_Constants;
using bilateral_msgs::msg::Gesture;
using bilateral_msgs::msg::HapticCue;
using bilateral_msgs::msg::MyoState;
using bilateral_msgs::msg::SupervisedUav;

namespace {

struct Uav {  // what one UAV's namespace received
  std::vector<Gesture> gestures;
  int myo = 0, hands = 0;
};

struct Station {
  std::vector<std::string> fleet;
  std::shared_ptr<N::SupervisionRouter> router;
  std::vector<Uav> uavs;
  std::vector<SupervisedUav> supervised;
  std::vector<HapticCue> cues;
  std::unique_ptr<N::SupervisionStationNode> station;
  std::vector<std::unique_ptr<N::SupervisedUavNode>> relays;

  explicit Station(std::size_t n) : uavs(n) {
    for (std::size_t k = 0; k < n; ++k) fleet.push_back("/uav" + std::to_string(k + 1));
    router = std::make_shared<N::SupervisionRouter>(fleet, N::stamp_from_seconds);
    for (std::size_t k = 0; k < n; ++k)
      relays.push_back(std::make_unique<N::SupervisedUavNode>(
          router, k,
          N::SupervisedUavNode::Outputs{[this, k](const Gesture& g) { uavs[k].gestures.push_back(g); },
                                        [this, k](const MyoState&) { ++uavs[k].myo; },
                                        [this, k](const geometry_msgs::msg::PointStamped&) { ++uavs[k].hands; }}));
    station = std::make_unique<N::SupervisionStationNode>(
        router, N::SupervisionStationNode::Outputs{[this](const SupervisedUav& s) { supervised.push_back(s); },
                                                   [this](const HapticCue& c) { cues.push_back(c); }});
    station->start(0);
  }
  void gesture(uint8_t g, double t) {
    Gesture m;
    m.gesture(g);
    m.source("myo");
    station->on_gesture(m, t);
  }
  void request(int index, double t) {
    SupervisedUav r;
    r.index(static_cast<uint8_t>(index));
    station->on_request(r, t);
  }
  std::size_t gestures_to(std::size_t k) const { return uavs[k].gestures.size(); }
};

}  // namespace

TEST(SupervisionRouter, TheDevicesReachTheSupervisedUavOnlyAndADoubleTapSupervisesTheNext) {
  Station s(3);
  ASSERT_EQ(s.supervised.size(), 1u);
  EXPECT_EQ(s.supervised[0].index(), 1);
  EXPECT_EQ(s.supervised[0].uav(), "/uav1");
  EXPECT_EQ(s.supervised[0].fleet_size(), 3);
  EXPECT_EQ(s.supervised[0].reason(), SU::BY_START);
  s.gesture(GC::WAVE_IN, 1);
  s.gesture(GC::REST, 1.2);
  s.station->on_myo(MyoState{});
  s.station->on_hand(geometry_msgs::msg::PointStamped{});
  EXPECT_EQ(s.gestures_to(0), 2u);
  EXPECT_EQ(s.uavs[0].myo, 1);
  EXPECT_EQ(s.uavs[0].hands, 1);
  for (std::size_t k : {1u, 2u}) EXPECT_EQ(s.gestures_to(k) + s.uavs[k].myo + s.uavs[k].hands, 0u);

  // Double taps: UAV 2, UAV 3, then back to UAV 1. The tap itself goes to nobody, nor does the
  // rest that follows it.
  for (const int expected : {2, 3, 1}) {
    s.gesture(GC::DOUBLE_TAP, 2);
    s.gesture(GC::REST, 2.1);
    EXPECT_EQ(s.supervised.back().index(), expected);
    EXPECT_EQ(s.supervised.back().reason(), SU::BY_GESTURE);
  }
  EXPECT_EQ(s.supervised.back().switch_number(), 3u);
  EXPECT_EQ(s.gestures_to(0), 2u);
  EXPECT_EQ(s.gestures_to(1) + s.gestures_to(2), 0u);
  s.gesture(GC::DOUBLE_TAP, 3);
  s.gesture(GC::WAVE_OUT, 3.5);
  s.station->on_myo(MyoState{});
  ASSERT_EQ(s.gestures_to(1), 1u);
  EXPECT_EQ(s.uavs[1].gestures[0].gesture(), GC::WAVE_OUT);
  EXPECT_EQ(s.uavs[1].myo, 1);
  EXPECT_EQ(s.uavs[0].myo, 1) << "UAV 1 hears no more of the Myo";
  EXPECT_EQ(s.router->counters().switches, 4u);
}

TEST(SupervisionRouter, APoseHeldIsReleasedWhereItWasHeldAndEachUavCountsItsOwnEvents) {
  Station s(2);
  s.gesture(GC::FIST, 1);  // adjusting UAV 1's r_s
  s.gesture(GC::DOUBLE_TAP, 2);
  ASSERT_EQ(s.gestures_to(0), 2u);
  EXPECT_EQ(s.uavs[0].gestures[1].gesture(), GC::REST) << "UAV 1's adjustment ends at its level";
  EXPECT_EQ(s.uavs[0].gestures[1].previous(), GC::FIST);
  EXPECT_EQ(s.gestures_to(1), 0u) << "UAV 2 is not adjusted by a fist made for UAV 1";
  s.gesture(GC::FIST, 3);
  s.gesture(GC::REST, 4);
  ASSERT_EQ(s.gestures_to(1), 2u);
  EXPECT_EQ(s.uavs[1].gestures[0].event_number(), 1u) << "UAV 2's stream has no gap for UAV 1's events";
  EXPECT_EQ(s.uavs[1].gestures[1].event_number(), 2u);
  EXPECT_EQ(s.uavs[1].gestures[1].previous(), GC::FIST);
  EXPECT_EQ(s.uavs[0].gestures[0].event_number(), 1u);
  EXPECT_EQ(s.uavs[0].gestures[1].event_number(), 2u);
  s.request(1, 5);  // back to UAV 1 at rest: nothing to release
  EXPECT_EQ(s.gestures_to(1), 2u);
}

TEST(SupervisionRouter, TheGuiSupervisesTheUavItNamesAndANameOutsideTheFleetIsRefused) {
  Station s(3);
  s.request(3, 1);
  EXPECT_EQ(s.supervised.back().index(), 3);
  EXPECT_EQ(s.supervised.back().uav(), "/uav3");
  EXPECT_EQ(s.supervised.back().reason(), SU::BY_GUI);
  s.request(3, 2);  // already supervised: no change announced
  s.request(0, 3);
  s.request(4, 4);
  EXPECT_EQ(s.supervised.size(), 2u);
  EXPECT_EQ(s.router->counters().requests_refused, 2u);
  EXPECT_EQ(s.router->supervised(), 2u);
}

TEST(SupervisionRouter, EveryUavsCueReachesTheArmbandWithItsNumber) {
  Station s(3);
  HapticCue c;
  c.pattern(bilateral_msgs::msg::HapticCue_Constants::PATTERN_WAVE);
  c.intensity(180);
  c.warning_code(1);
  c.cue_number(7);
  s.relays[2]->on_cue(c);  // UAV 3 asks for help while UAV 1 is supervised
  s.relays[0]->on_cue(c);
  ASSERT_EQ(s.cues.size(), 2u);
  EXPECT_EQ(s.cues[0].uav(), 3);
  EXPECT_EQ(s.cues[1].uav(), 1);
  EXPECT_EQ(s.cues[0].pattern(), c.pattern());
  EXPECT_EQ(s.cues[0].intensity(), 180);
  EXPECT_EQ(s.cues[0].warning_code(), 1);
  EXPECT_EQ(s.cues[0].cue_number(), 1u) << "the armband's cues numbered by the station";
  EXPECT_EQ(s.cues[1].cue_number(), 2u);
}

TEST(SupervisionRouter, AFleetTheArmbandCannotNameIsRefusedAndANodeGoneTakesItsOutputs) {
  EXPECT_THROW(N::SupervisionRouter({}, N::stamp_from_seconds), std::invalid_argument);
  EXPECT_THROW(N::SupervisionRouter(std::vector<std::string>(9, "/uav"), N::stamp_from_seconds), std::invalid_argument);
  Station s(2);
  s.relays[0].reset();  // its publishers are gone with it: nothing calls them
  s.gesture(GC::FIST, 1);
  EXPECT_EQ(s.gestures_to(0), 0u);
  s.station.reset();
  s.relays[1]->on_cue(HapticCue{});
  EXPECT_TRUE(s.cues.empty());
}

// The simulated supervisor on such a station (operator_sim --fleet --devices): it double-taps,
// long enough for a 10 Hz poll, until the station supervises the UAV it serves, waiting for the
// station's answer between taps; the UAV served acts only once the station supervises it.
TEST(StationTaps, TheSupervisorDoubleTapsUntilTheStationSupervisesTheUavItServes) {
  N::StationTaps taps;
  EXPECT_FALSE(taps.pose(1, -1, 0.0)) << "the station's choice not known yet: no tap";
  EXPECT_EQ(taps.pose(1, 0, 1.0), GC::DOUBLE_TAP);
  EXPECT_EQ(taps.pose(1, 0, 1.0 + N::StationTaps::kHoldS - 0.01), GC::DOUBLE_TAP) << "held for the poll";
  EXPECT_TRUE(taps.tapping(1.0 + N::StationTaps::kHoldS - 0.01));
  EXPECT_EQ(taps.pose(1, 0, 1.0 + N::StationTaps::kHoldS + 0.01), GC::REST);
  EXPECT_FALSE(taps.tapping(1.0 + N::StationTaps::kHoldS + 0.01));
  const double settled = 1.0 + N::StationTaps::kHoldS + N::StationTaps::kSettleS;
  EXPECT_EQ(taps.pose(1, 0, settled - 0.01), GC::REST) << "waiting for the station's answer";
  EXPECT_EQ(taps.pose(1, 0, settled + 0.01), GC::DOUBLE_TAP) << "no answer: tap again";
  EXPECT_FALSE(taps.pose(1, 1, settled + N::StationTaps::kHoldS + 0.05))
      << "answered within the pause: the served UAV's own pose at once (a fingers-spread it shows)";
  EXPECT_FALSE(taps.pose(1, 1, settled + 2.0)) << "supervised: the served UAV's own pose";
  EXPECT_FALSE(taps.pose(-1, 1, settled + 3.0)) << "nobody served";
  EXPECT_EQ(taps.taps(), 2);

  N::Attention attention;
  int supervised = 0;
  attention.set_gate([&](int uav) { return uav == supervised; });
  EXPECT_TRUE(attention.request(0));
  attention.release(0);
  EXPECT_FALSE(attention.request(1)) << "served, but the station still gives the devices to UAV 0";
  EXPECT_EQ(attention.served(), 1);
  supervised = 1;
  EXPECT_TRUE(attention.request(1));
}
