// The reconfiguration's radio messages: every type survives the round trip, and
// neither a truncated payload nor another module's message decodes.
#include <gtest/gtest.h>

#include "swarmsim/reconfig/reconfig_messages.h"

namespace swarmsim::reconfig {
namespace {

TEST(ReconfigMessages, EveryTypeRoundTrips) {
  Message target;
  target.type = MessageType::kTarget;
  target.sender = 4;
  target.uav = 7;
  target.target_m = {12.5, -3.25};
  target.dz_m = 10.0;
  target.slot_offset_m = {-5.0, 8.66};
  target.candidates = {4, 0, 7, 1};
  const auto bytes = Encode(target);
  EXPECT_EQ(bytes.size(), 6u + 4u + 40u + 2u + 16u);
  const auto back = Decode(bytes);
  ASSERT_TRUE(back);
  EXPECT_EQ(back->type, MessageType::kTarget);
  EXPECT_EQ(back->sender, 4);
  EXPECT_EQ(back->uav, 7);
  EXPECT_EQ(back->target_m, target.target_m);
  EXPECT_EQ(back->dz_m, 10.0);
  EXPECT_EQ(back->slot_offset_m, target.slot_offset_m);
  EXPECT_EQ(back->candidates, target.candidates);

  Message ready;
  ready.type = MessageType::kReady;
  ready.sender = 2;
  ready.position_m = {1.0, 2.0, 30.5};
  EXPECT_EQ(Decode(Encode(ready))->position_m, ready.position_m);

  Message ack;
  ack.type = MessageType::kStageAck;
  ack.stage = 3;
  EXPECT_EQ(Decode(Encode(ack))->stage, 3);
  ack.type = MessageType::kTargetAck;
  EXPECT_EQ(Decode(Encode(ack))->type, MessageType::kTargetAck);

  Message done;
  done.type = MessageType::kStage;
  done.stage = kStageDone;
  done.leave_ns = 92'710'000'000;
  EXPECT_EQ(Decode(Encode(done))->leave_ns, done.leave_ns);
}

TEST(ReconfigMessages, MalformedOrForeignPayloadsAreRejected) {
  Message m;
  m.type = MessageType::kTarget;
  m.candidates = {1, 2};
  auto bytes = Encode(m);
  bytes.pop_back();
  EXPECT_FALSE(Decode(bytes));  // candidate list cut short
  EXPECT_FALSE(Decode({}));
  // A MUSCOP message (23 bytes, type 1..7 first) and a take-off message start with a small type.
  std::vector<std::uint8_t> muscop(23, 0);
  muscop[0] = 6;
  EXPECT_FALSE(Decode(muscop));
  Message stage;
  stage.type = MessageType::kStage;
  stage.stage = 5;  // no such stage
  EXPECT_FALSE(Decode(Encode(stage)));
}

}  // namespace
}  // namespace swarmsim::reconfig
