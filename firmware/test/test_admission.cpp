// The server's admission policy on a fake clock: slots, idle eviction, strangers' share,
// probation, promotion and the pacing of failed authentications.
#include <gtest/gtest.h>

#include <vector>

#include "robot_core/admission.hpp"

using robot::Admission;
using robot::Connection;
using V = Admission::Verdict;

TEST(Admission, WithoutAKeyTheLongestSilentMakesRoomOnlyOnceIdle) {
    const Admission a(2, false, 5000);
    std::vector<Connection> c = {{1, false, false, 0, 0, 900}, {2, false, false, 0, 0, 100}};
    EXPECT_EQ(a.admit({c[0]}, 1000).verdict, V::Admit);
    EXPECT_EQ(a.admit(c, 1000).verdict, V::Busy);  // both talked within 5 s
    const auto d = a.admit(c, 5100);
    EXPECT_EQ(d.verdict, V::Admit);
    EXPECT_EQ(d.evict, 2);
    EXPECT_STREQ(d.why, "error evicted: idle");
}

TEST(Admission, StrangersHoldHalfTheSlotsAndNeverPushOutAnOwner) {
    const Admission a(4, true, 5000);
    EXPECT_EQ(Admission::stranger_slots(4), 2);
    std::vector<Connection> c = {{1, true}, {2, true}, {3, false, false, 0, 1000}};
    EXPECT_EQ(a.admit(c, 1500).verdict, V::Admit);  // one stranger of two allowed
    c.push_back({4, false, false, 0, 1200});
    auto d = a.admit(c, 1500);  // the share is full and both are in their grace period
    EXPECT_EQ(d.verdict, V::Probation);
    EXPECT_FALSE(d.evict);
    d = a.admit(c, 3100);  // 3 has had its 2 s: the oldest stranger goes
    EXPECT_EQ(d.verdict, V::Admit);
    EXPECT_EQ(d.evict, 3);
    c[3].failures = 1;  // a guesser goes first, grace or not
    d = a.admit(c, 1500);
    EXPECT_EQ(d.evict, 4);
    EXPECT_STREQ(d.why, "error evicted: not authenticated");
    const std::vector<Connection> owners = {{1, true}, {2, true}, {3, true}, {4, true}};
    EXPECT_EQ(a.admit(owners, 9000).verdict, V::Probation);  // full of owners: a handshake lane
    EXPECT_FALSE(a.admit(owners, 9000).evict);
}

TEST(Admission, ProbationIsBoundedAndAKeyOutranksAStranger) {
    const Admission a(2, true, 5000);
    std::vector<Connection> c = {{1, true}, {2, false, false, 0, 100}};
    for (int i = 0; i < Admission::kMaxProbation; ++i) c.push_back({10 + i, false, true, 0, 200u + i});
    const auto d = a.admit(c, 300);
    EXPECT_EQ(d.verdict, V::Probation);
    EXPECT_EQ(d.evict, 10);  // the oldest waiting one
    EXPECT_STREQ(d.why, "error busy");
    c[2].authenticated = true;  // 10 has the key: the stranger 2 gives up its slot, grace or not
    const auto p = a.promote(10, c, 300);
    EXPECT_EQ(p.verdict, V::Admit);
    EXPECT_EQ(p.evict, 2);
    const std::vector<Connection> owners = {{1, true}, {2, true}, {3, true, true}};
    EXPECT_EQ(a.promote(3, owners, 300).verdict, V::Busy);
}

TEST(Admission, FailedAuthenticationsArePacedAndForgiven) {
    Admission a(4, true, 5000);
    std::vector<uint64_t> at;
    for (int i = 0; i < 7; ++i) at.push_back(a.next_failure_answer(10000));  // all at once
    const std::vector<uint64_t> want = {11000, 12000, 14000, 18000, 26000, 42000, 58000};
    EXPECT_EQ(at, want);
    EXPECT_EQ(a.failures_in_a_row(), 7);
    EXPECT_EQ(a.next_failure_answer(200000), 201000);  // a quiet minute: from 1 s again
    a.auth_succeeded();
    EXPECT_EQ(a.failures_in_a_row(), 0);
    EXPECT_EQ(a.next_failure_answer(201500), 202500);
}
