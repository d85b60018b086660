// The light-joint note of a failed search (core/ocp/LightJoints.hpp): it names the joint whose
// effective inertia D_ii is smallest when that is below 1e-3 kg·m² and the model has no rotor
// inertia for it, with the project key that adds one.

#include "core/io/ProjectOptions.hpp"
#include "core/io/ProjectProblem.hpp"
#include "core/ocp/LightJoints.hpp"
#include "core/ocp/MaxPayloadSearch.hpp"
#include "core/ocp/OptimalControlProblem.hpp"

#include <gtest/gtest.h>

#include <string>

using namespace payload;

namespace {

std::string model(const char* path) { return std::string(PAYLOAD_SOURCE_DIR) + "/" + path; }

TEST(LightJoints, NamesTheUr5WristWithItsInertiaFromTheUrdf) {
  const LoadedProblem l = loadProblemFile(model("models/ur5/ur5.json"));
  const std::string note = lightJointNote(l.problem);
  // D_66 is the last body's inertia about joint 6's axis: its centre of mass lies on the
  // axis and nothing hangs below it (tool0 is massless), so D_66 = izz of wrist_3_link in
  // models/ur5/ur5.urdf, 1.321e-4 kg·m², whatever the other joints' angles.
  EXPECT_NE(note.find("'wrist_3_joint' moves only 0.00013 kg*m^2"), std::string::npos) << note;
  EXPECT_NE(note.find("motors.wrist_3_joint.rotorInertia"), std::string::npos) << note;
}

TEST(LightJoints, SaysNothingWhenTheDrivesAreModelledOrTheLinksAreHeavy) {
  EXPECT_EQ(lightJointNote(loadProblemFile(model("models/ur5/ur5-drives.json")).problem), "");
  EXPECT_EQ(lightJointNote(loadProblemFile(model("models/twolink/twolink.json")).problem), "");
  EXPECT_EQ(lightJointNote(loadProblemFile(model("models/puma560/puma560.json")).problem), "");
}

TEST(LightJoints, ASolverFailureOnALightArmSaysWhichJointAndWhatToSet) {
  const LoadedProblem l = loadProblemFile(model("models/ur5/ur5.json"));
  PayloadSearchOptions o = payloadSearchOptionsFrom(l.project.solver);  // no direct seed: fast
  const PayloadSearchResult r = findMaxPayload(l.problem, o);
  ASSERT_EQ(r.status, "solver_failed") << r.message;
  EXPECT_NE(r.message.find("motors.wrist_3_joint.rotorInertia"), std::string::npos) << r.message;
}

}  // namespace
