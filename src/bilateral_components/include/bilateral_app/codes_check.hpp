// Compile-time agreement of the core's enums with the IDL constants (the single source of the
// wire values): a changed IDL constant breaks the build here, not a run.
#pragma once
#include "bilateral_core/codes.hpp"
#include "bilateral_core/operator_logic.hpp"
#include "bilateral_msgs/reflection.hpp"

namespace bilateral::app::codes_check {
namespace WC = bilateral_msgs::msg::Warning_Constants;
namespace HC = bilateral_msgs::msg::HapticCue_Constants;
namespace GC = bilateral_msgs::msg::Gesture_Constants;
using core::code;
using W = core::WarningCode;
static_assert(code(W::HelpRequestedBlocked) == WC::HELP_REQUESTED_BLOCKED);
static_assert(code(W::SafetyDistanceBreached) == WC::SAFETY_DISTANCE_BREACHED);
static_assert(code(W::TargetUnreachableRedefined) == WC::TARGET_UNREACHABLE_REDEFINED);
static_assert(code(W::StateLost) == WC::STATE_LOST);
static_assert(code(W::DeviceLost) == WC::DEVICE_LOST);
static_assert(code(W::TargetRejected) == WC::TARGET_REJECTED);
static_assert(code(W::Collision) == WC::COLLISION);
static_assert(code(W::TargetReached) == WC::TARGET_REACHED);
static_assert(code(W::UnsafeValueRefused) == WC::UNSAFE_VALUE_REFUSED);
static_assert(code(W::DeviceFault) == WC::DEVICE_FAULT);
static_assert(code(W::WayBlockedByUav) == WC::WAY_BLOCKED_BY_UAV);
static_assert(code(core::HapticPattern::Stop) == HC::PATTERN_STOP);
static_assert(code(core::HapticPattern::Pulse) == HC::PATTERN_PULSE);
static_assert(code(core::HapticPattern::Wave) == HC::PATTERN_WAVE);
static_assert(static_cast<uint8_t>(core::Pose::Rest) == GC::REST);
static_assert(static_cast<uint8_t>(core::Pose::Fist) == GC::FIST);
static_assert(static_cast<uint8_t>(core::Pose::WaveIn) == GC::WAVE_IN);
static_assert(static_cast<uint8_t>(core::Pose::WaveOut) == GC::WAVE_OUT);
static_assert(static_cast<uint8_t>(core::Pose::FingersSpread) == GC::FINGERS_SPREAD);
static_assert(static_cast<uint8_t>(core::Pose::DoubleTap) == GC::DOUBLE_TAP);
static_assert(static_cast<uint8_t>(core::Pose::Unknown) == GC::UNKNOWN);
}  // namespace bilateral::app::codes_check
