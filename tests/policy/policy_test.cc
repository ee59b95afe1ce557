// The policy spec's arrays, the wire format and the remote client's failure paths.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <functional>
#include <thread>

#include <gtest/gtest.h>
#include <zmq.hpp>

#include "core/status.h"
#include "policy/episode_setup.h"
#include "policy/observation.h"
#include "policy/protocol.h"
#include "policy/remote_policy.h"

namespace omniumi::policy {
namespace {

tasks::TaskObservation Obs(double t) {
  tasks::TaskObservation o;
  o.t = t;
  o.frame.t = t + 0.5;
  o.T_start_tcp.translation() = Eigen::Vector3d(t, 2 * t, 3 * t);
  o.gripper_width = 0.05;
  o.frame.gripper.grasp_force = 10 * t;
  o.frame.tactile_left[3] = 1e-4 * t;
  return o;
}

TEST(ObsHistory, StacksOldestFirstAndPadsWithTheFirst) {
  ObsSpec s;
  s.horizon = 3;
  s.rgb = s.depth = false;
  ObsHistory h(s);
  EXPECT_TRUE(h.Build().empty());
  h.Push(Obs(0.1));
  ArrayMap m = h.Build();
  ASSERT_EQ(m.at("t").shape, (std::vector<std::int64_t>{3}));
  EXPECT_DOUBLE_EQ(m.at("t").as<double>()[0], 0.1);
  EXPECT_DOUBLE_EQ(m.at("t").as<double>()[2], 0.1);
  for (int i = 2; i <= 5; ++i) h.Push(Obs(0.1 * i));
  m = h.Build();
  EXPECT_DOUBLE_EQ(m.at("t").as<double>()[0], 0.3);
  EXPECT_DOUBLE_EQ(m.at("t").as<double>()[1], 0.4);
  EXPECT_DOUBLE_EQ(m.at("t").as<double>()[2], 0.5);
  EXPECT_EQ(m.at("tcp_pos").shape, (std::vector<std::int64_t>{3, 3}));
  EXPECT_DOUBLE_EQ(m.at("tcp_pos").as<double>()[3 * 2 + 1], 1.0);
  EXPECT_EQ(m.at("tactile_markers").shape, (std::vector<std::int64_t>{3, 2, 63, 2}));
  EXPECT_EQ(m.at("tactile_z").dtype, DType::kF32);
  EXPECT_EQ(m.count("rgb"), 0u);
  for (const KeyDoc& k : ObservationKeys(s)) EXPECT_EQ(m.count(k.name), 1u) << k.name;
}

TEST(ObservationView, RebuildsTheNewestStep) {
  ObsSpec s;
  s.rgb = s.depth = false;
  ObsHistory h(s);
  h.Push(Obs(0.1));
  h.Push(Obs(0.2));
  ObservationView v;
  v.Set(h.Build(), ObsHistory::Context(Obs(0.0)));
  EXPECT_DOUBLE_EQ(v.obs().t, 0.2);
  EXPECT_DOUBLE_EQ(v.obs().frame.gripper.grasp_force, 2.0);
  EXPECT_NEAR(v.obs().T_start_tcp.translation().z(), 0.6, 1e-15);
  EXPECT_DOUBLE_EQ(v.obs().frame.tactile_left[3], 2e-5);
  EXPECT_EQ(v.obs().depth, nullptr);
  ArrayMap bad = h.Build();
  bad.erase("f_int");
  EXPECT_THROW(v.Set(bad, ObsHistory::Context(Obs(0))), core::UserError);
  bad = h.Build();
  bad.at("tcp_pos").shape = {2, 4};
  EXPECT_THROW(v.Set(bad, ObsHistory::Context(Obs(0))), core::UserError);
}

TEST(Protocol, ArraysSurviveTheWire) {
  ArrayMap m;
  Array a(DType::kU8, {2, 3, 3});
  for (std::size_t i = 0; i < a.data.size(); ++i) a.data[i] = static_cast<unsigned char>(i);
  m["img"] = a;
  Array f(DType::kF32, {4});
  f.as<float>()[2] = 1.5f;
  m["f"] = f;
  MessageWriter w(3);
  w.Str("op", "act");
  w.Int("step", 7);
  w.Arrays("obs", m);
  const Message msg(w.data(), w.size());
  EXPECT_EQ(msg.Str("op"), "act");
  EXPECT_EQ(msg.Number("step"), 7.0);
  const ArrayMap back = msg.Arrays("obs");
  EXPECT_EQ(back.at("img").shape, a.shape);
  EXPECT_EQ(back.at("img").data, a.data);
  EXPECT_EQ(back.at("f").as<float>()[2], 1.5f);
  EXPECT_THROW((void)msg.Str("nope"), ProtocolError);
  EXPECT_THROW(Message("\x01\x02", 2), ProtocolError);
}

// A message whose bytes are written by hand: {"actions": {"dtype": "float64", "shape": [rows, 13],
// "data": <empty bin>}}.
std::string ActionsDeclaring(std::uint64_t rows) {
  std::string m =
      "\x81\xa7"
      "actions"
      "\x83\xa5"
      "dtype"
      "\xa7"
      "float64"
      "\xa5"
      "shape"
      "\x92\xcf";
  for (int b = 7; b >= 0; --b) m += static_cast<char>((rows >> (8 * b)) & 0xff);
  m += "\x0d\xa4"
       "data"
       "\xc4";
  m += '\0';
  return m;
}

TEST(Protocol, DeclaredSizesAreCheckedBeforeAnythingIsRead) {
  // 2^61 x 13 x 8 bytes overflows 64 bits to 0, the size of the empty data (was a SIGSEGV).
  for (const std::uint64_t rows :
       {std::uint64_t{1} << 61, std::uint64_t{1} << 62, ~std::uint64_t{0}}) {
    const std::string bytes = ActionsDeclaring(rows);
    const Message msg(bytes.data(), bytes.size());
    EXPECT_THROW((void)msg.OneArray("actions"), ProtocolError) << rows;
  }
  Array huge;
  huge.shape = {std::int64_t{1} << 61, 13};
  tasks::ActionChunk c;
  EXPECT_NE(ActionsFromArray(huge, &c).find("rows, at most 1024"), std::string::npos);
  huge.shape = {2, 13};
  EXPECT_NE(ActionsFromArray(huge, &c).find("0 bytes for shape [2,13]"), std::string::npos);
  // A header declaring 2^32 - 1 entries with nothing after it: refused, not allocated.
  const std::string big_array = std::string(
      "\x81\xa1"
      "a"
      "\xdd\xff\xff\xff\xff");
  EXPECT_THROW(Message(big_array.data(), big_array.size()), ProtocolError);
  const std::string big_map = std::string("\xdf\xff\xff\xff\xff");
  EXPECT_THROW(Message(big_map.data(), big_map.size()), ProtocolError);
  // 100 000 nested arrays: refused at the depth limit.
  const std::string deep =
      "\x81\xa1"
      "a" +
      std::string(100000, '\x91') + "\xc0";
  EXPECT_THROW(Message(deep.data(), deep.size()), ProtocolError);
  EXPECT_THROW(Message("", 0), ProtocolError);
}

TEST(Protocol, DecodedArraysOutliveTheReceivedBuffer) {
  Array a(DType::kF64, {3, 13});
  for (int i = 0; i < 39; ++i) a.as<double>()[i] = 0.25 * i;
  MessageWriter w(1);
  w.OneArray("actions", a);
  std::string buffer(w.data(), w.size());
  const Message msg(buffer.data(), buffer.size());
  std::fill(buffer.begin(), buffer.end(), '\xff');  // what a freed zmq::message_t may hold
  buffer = std::string();
  const Array back = msg.OneArray("actions");
  EXPECT_EQ(back.data, a.data);
}

TEST(Actions, ShapeAndDtypeAreChecked) {
  tasks::ActionChunk c;
  EXPECT_NE(ActionsFromArray(Array(DType::kF64, {4, 12}), &c).find("expected [N,13]"),
            std::string::npos);
  EXPECT_NE(ActionsFromArray(Array(DType::kU8, {1, 13}), &c).find("dtype"), std::string::npos);
  Array ok(DType::kF32, {2, 13});
  ok.as<float>()[13 + 12] = 0.03f;
  EXPECT_EQ(ActionsFromArray(ok, &c), "");
  ASSERT_EQ(c.size(), 2u);
  EXPECT_FLOAT_EQ(static_cast<float>(c[1].w_g), 0.03f);
  const Array round = ActionsToArray(c);
  EXPECT_EQ(round.shape, (std::vector<std::int64_t>{2, 13}));
}

TEST(MakeTaskAndPolicy, SetsTheTasksKeyElseThePolicysAndLeavesSkippedKeys) {
  const auto tp =
      MakeTaskAndPolicy("bottle_pick_place", "ref-grasp-force",
                        {"mass_kg=0.6", "grasp_force_N=12", "gains.bilateral.kp=3"},
                        [](const std::string& key) { return key.starts_with("gains."); });
  EXPECT_EQ(tp.task->name(), "bottle_pick_place");
  EXPECT_EQ(tp.policy->name(), "ref-grasp-force");
  EXPECT_DOUBLE_EQ(tp.task->params().Get("mass_kg"), 0.6);
  EXPECT_DOUBLE_EQ(tp.policy->params().Get("grasp_force_N"), 12.0);
  // Without the skip the gains key is an unknown parameter; a policy of another task is refused.
  EXPECT_THROW(MakeTaskAndPolicy("bottle_pick_place", "ref-grasp-force", {"gains.bilateral.kp=3"}),
               core::UserError);
  EXPECT_THROW(MakeTaskAndPolicy("whiteboard_erase", "ref-grasp-force", {}), core::UserError);
  EXPECT_THROW(MakeTaskAndPolicy("bottle_pick_place", "ref-grasp-force", {"grasp_force_N"}),
               core::UserError);
}

TEST(RemotePolicy, AddressesAreChecked) {
  EXPECT_THROW(RemotePolicy("tcp://localhost", "t"), core::UserError);
  EXPECT_THROW(RemotePolicy("tcp://:99x", "t"), core::UserError);
  EXPECT_NO_THROW(RemotePolicy("tcp://127.0.0.1:5555", "t"));
  EXPECT_THROW(MakePolicy("no-such-policy", "nested_cup_release"), core::UserError);
}

TEST(RemotePolicy, NoServerIsATimeout) {
  RemotePolicy p("tcp://127.0.0.1:9", "nested_cup_release");  // nothing listens on port 9
  p.params().Set("timeout_s", 0.2);
  p.Reset(0);
  const tasks::ActionChunk c = p.Act(Obs(0.0));
  EXPECT_TRUE(c.empty());
  EXPECT_EQ(p.failure().rfind("policy timeout: no reply from tcp://127.0.0.1:9 within 0.2 s", 0),
            0u)
      << p.failure();
}

// A server thread answering each request with `reply(request)`.
template <typename F>
std::string ServeOnce(zmq::socket_t& rep, int requests, F reply) {
  std::string last;
  for (int i = 0; i < requests; ++i) {
    zmq::message_t m;
    if (!rep.recv(m)) break;
    const Message req(m.data(), m.size());
    last = req.Str("op");
    const std::string out = reply(req);
    rep.send(zmq::buffer(out), zmq::send_flags::none);
  }
  return last;
}

std::string Bytes(const MessageWriter& w) { return {w.data(), w.size()}; }

TEST(RemotePolicy, BadRepliesEndTheEpisodeWithTheReason) {
  struct Case {
    std::string name;
    std::function<std::string()> act_reply;
    std::string expect;
  };
  const std::vector<Case> cases = {
      {"error",
       [] {
         MessageWriter w(1);
         w.Str("error", "model crashed");
         return Bytes(w);
       },
       "policy error: model crashed"},
      {"shape",
       [] {
         MessageWriter w(1);
         w.OneArray("actions", Array(DType::kF64, {3, 7}));
         return Bytes(w);
       },
       "policy reply: actions: shape [3,7], expected [N,13]"},
      {"not an array",
       [] {
         MessageWriter w(1);
         w.Str("actions", "not an array");
         return Bytes(w);
       },
       "policy reply: actions: expected an array map"},
      {"garbage", [] { return std::string("\xc1"); }, "policy reply: not a MessagePack"},
      {"error text that is not UTF-8",
       [] {
         MessageWriter w(1);
         w.Str("error", "\xff\xfe boom\n");
         return Bytes(w);
       },
       "policy error: \\xff\\xfe boom\\x0a"},
      {"2^61 rows and no data", [] { return ActionsDeclaring(std::uint64_t{1} << 61); },
       "policy reply: actions: 0 bytes do not fit its shape and dtype"},
      {"a valid chunk and 2 MB more",
       [] {
         MessageWriter w(2);
         w.OneArray("actions", Array(DType::kF64, {16, 13}));
         w.Str("padding", std::string(2 << 20, 'x'));
         return Bytes(w);
       },
       "policy timeout: no reply from"},
  };
  zmq::context_t ctx(1);
  for (const auto& c : cases) {
    zmq::socket_t rep(ctx, zmq::socket_type::rep);
    rep.bind("tcp://127.0.0.1:*");  // a free port
    const std::string url = rep.get(zmq::sockopt::last_endpoint);
    std::thread server([&] {
      ServeOnce(rep, 2, [&](const Message& req) {
        if (req.Str("op") == "reset") {
          MessageWriter w(1);
          w.Str("ok", "yes");
          return Bytes(w);
        }
        return c.act_reply();
      });
    });
    RemotePolicy p(url, "nested_cup_release");
    p.params().Set("rgb", 0);
    p.params().Set("depth", 0);
    p.params().Set("timeout_s", 1.0);
    p.Reset(0);
    EXPECT_TRUE(p.Act(Obs(0.0)).empty()) << c.name;
    EXPECT_EQ(p.failure().rfind(c.expect, 0), 0u) << c.name << ": " << p.failure();
    if (c.name == "a valid chunk and 2 MB more") {
      EXPECT_NE(p.failure().find("a reply over 1048576 bytes is dropped unread"),
                std::string::npos);
    }
    server.join();
  }
}

}  // namespace
}  // namespace omniumi::policy

namespace omniumi::policy {
namespace {

TEST(RemotePolicy, LatencyHoldsTheLastCommandAndDropsThePassedRows) {
  zmq::context_t ctx(1);
  zmq::socket_t rep(ctx, zmq::socket_type::rep);
  rep.bind("tcp://127.0.0.1:*");
  const std::string url = rep.get(zmq::sockopt::last_endpoint);
  std::thread server([&] {
    ServeOnce(rep, 3, [&](const Message& req) {
      MessageWriter w(1);
      if (req.Str("op") == "reset") {
        w.Str("ok", "yes");
      } else {
        tasks::ActionChunk chunk(4);
        for (int i = 0; i < 4; ++i) chunk[static_cast<std::size_t>(i)].d.x() = 0.01 * (i + 1);
        w.OneArray("actions", ActionsToArray(chunk));
      }
      return Bytes(w);
    });
  });
  RemotePolicy p(url, "nested_cup_release");
  p.params().Set("rgb", 0);
  p.params().Set("depth", 0);
  p.params().Set("latency_steps", 2);
  p.params().Set("control_hz", 20);
  EXPECT_DOUBLE_EQ(p.control_hz(), 20.0);
  p.Reset(0);
  tasks::TaskObservation o = Obs(0.0);
  o.T_start_tcp.translation() = Eigen::Vector3d(0.5, 0, 0);
  const tasks::ActionChunk first = p.Act(o);
  ASSERT_EQ(first.size(), 4u) << p.failure();
  EXPECT_DOUBLE_EQ(first[0].d.x(), 0.5);  // held: where the TCP is
  EXPECT_DOUBLE_EQ(first[1].d.x(), 0.5);
  EXPECT_DOUBLE_EQ(first[2].d.x(), 0.03);  // rows 2, 3 of the reply
  EXPECT_DOUBLE_EQ(first[3].d.x(), 0.04);
  const tasks::ActionChunk second = p.Act(o);
  ASSERT_EQ(second.size(), 4u) << p.failure();
  EXPECT_DOUBLE_EQ(second[0].d.x(), 0.04);  // held: the last command
  server.join();
}

}  // namespace
}  // namespace omniumi::policy
