// What the contact a task is taught on must see in its demonstration, from the contact's
// data sheet (task key `contact:`, model/README.md). A snap-through contact (a button)
// gives way at its snap force and then pushes back with its holding force. A demonstration
// that never snaps it (its force never reaches the snap force, and the contact never gives
// way in it) or holds with no more than the holding force cannot be reproduced: the
// reproduction stays on the contact's spring, or the contact pushes the arm back along the
// path, the nearest sample falls back to the approach and the press starts again (a limit
// cycle). The code generator checks both and warns, naming the reason; the tables it writes
// are the same.
#pragma once

#include <string>
#include <vector>

namespace tandem::codegen {

struct DemonstrationRecording;

struct ContactExpectation {
  double snap_force = 0.0;     // N: the force at which the contact gives way; 0: none
  double holding_force = 0.0;  // N: the force it pushes back with once it gave way; 0: none
  double hold_s = 0.25;        // s: the demonstration's final stretch that is its hold
};

// "" if the expectation is valid (forces finite and >= 0, holding_force below a given
// snap_force, hold_s finite and > 0), else the offending key.
std::string invalidExpectation(const ContactExpectation& contact);

// One warning per unmet expectation, each naming its key, what the demonstration shows (the
// largest contact force |f| and its sample; the median |f| over the last hold_s) and why the
// reproduction cannot work. Empty if both are met or not given.
std::vector<std::string> contactWarnings(const DemonstrationRecording& demo,
                                         const ContactExpectation& contact);

}  // namespace tandem::codegen
