#include "tandem/protocol/messages.hpp"

namespace tandem::protocol {

const char* toString(DecodeError e) {
  switch (e) {
    case DecodeError::kNone:
      return "none";
    case DecodeError::kType:
      return "unexpected frame type";
    case DecodeError::kLength:
      return "payload length does not match the frame type";
    case DecodeError::kJointCount:
      return "joint count does not match the robot";
    case DecodeError::kObstacleCount:
      return "obstacle count above the maximum";
    case DecodeError::kFlags:
      return "unknown flag bits";
  }
  return "unknown";
}

}  // namespace tandem::protocol
