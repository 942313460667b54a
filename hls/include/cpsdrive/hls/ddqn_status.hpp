// cpsdrive/hls/ddqn_status.hpp - operation codes and status codes of the DDQN accelerator.
//
// Role: the contract of the accelerator's control registers, shared by the kernel, the
// firmware's accelerator driver and the host. Plain enums of fixed values, never reordered.
// Never depends on anything outside hls/.
#pragma once

#include <stdint.h>

namespace cpsdrive::hls {

enum ddqn_op : uint32_t {
  DDQN_OP_INFER = 0,          // Q-values and greedy action of state[0]
  DDQN_OP_TRAIN = 1,          // one optimizer step on a batch of transitions
  DDQN_OP_SOFT_UPDATE = 2,    // target <- phi * target + (1 - phi) * online
  DDQN_OP_LOAD_WEIGHTS = 3,   // online <- image, target <- online, momentum <- 0
  DDQN_OP_STORE_WEIGHTS = 4,  // image <- online
  DDQN_OP_SYNC_TARGET = 5,    // target <- online (hard update)
  DDQN_OP_COUNT
};

// Status of the last operation. Every error leaves the network state untouched, except
// DDQN_ST_ACTION_SKIPPED, which reports that a training step ran without some transitions.
enum ddqn_status : uint32_t {
  DDQN_ST_OK = 0,
  DDQN_ST_BAD_OP = 1,           // op code not in ddqn_op
  DDQN_ST_BAD_BATCH = 2,        // batch size 0 or larger than max_batch
  DDQN_ST_ACTION_SKIPPED = 3,   // some transitions had an action index >= n_actions
  DDQN_ST_NO_VALID_SAMPLE = 4,  // every transition of the batch was invalid: no step taken
  DDQN_ST_BAD_LENGTH = 5,       // weight image length differs from the network's
  DDQN_ST_BAD_MAGIC = 6,        // weight image does not start with the magic word
  DDQN_ST_BAD_LAYOUT = 7,       // weight image is for another network shape or width
  DDQN_ST_BAD_CHECKSUM = 8,     // weight image CRC-32 mismatch (corrupt image)
  DDQN_ST_BAD_VALUE = 9,        // a weight word does not fit the weight type's width
};

// Human-readable name of a status (for logs and test reports; not used in hardware).
inline const char* ddqn_status_name(uint32_t s) {
  switch (s) {
    case DDQN_ST_OK:
      return "ok";
    case DDQN_ST_BAD_OP:
      return "bad op code";
    case DDQN_ST_BAD_BATCH:
      return "bad batch size";
    case DDQN_ST_ACTION_SKIPPED:
      return "transitions with out-of-range action skipped";
    case DDQN_ST_NO_VALID_SAMPLE:
      return "no valid transition in batch";
    case DDQN_ST_BAD_LENGTH:
      return "weight image has the wrong length";
    case DDQN_ST_BAD_MAGIC:
      return "weight image has a bad magic word";
    case DDQN_ST_BAD_LAYOUT:
      return "weight image is for another network layout";
    case DDQN_ST_BAD_CHECKSUM:
      return "weight image checksum mismatch";
    case DDQN_ST_BAD_VALUE:
      return "weight value out of range for the weight type";
    default:
      return "unknown status";
  }
}

}  // namespace cpsdrive::hls
