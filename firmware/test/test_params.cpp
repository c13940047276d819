// Runtime parameters: ranges, the stored blob, schema upgrades, and the commands.
#include <gtest/gtest.h>

#include <map>
#include <optional>
#include <vector>
#include <string>

#include "fixture.hpp"
#include "robot_core/param_store.hpp"
#include "robot_core/params.hpp"

namespace {

using robot::RobotConfig;

class MemoryStorage : public robot::ParamStorage {
public:
    std::optional<std::string> blob;
    bool fail = false;
    std::optional<std::string> read() override { return blob; }
    bool write(const std::string& b) override {
        if (fail) return false;
        blob = b;
        return true;
    }
    bool erase() override {
        blob.reset();
        return true;
    }
};

bool has(const robot::ParamLoad& load, const std::string& item) {
    for (const auto& r : load.reset)
        if (r == item) return true;
    return false;
}

}  // namespace

TEST(Params, EveryParameterRoundTripsThroughTheBlobExactly) {
    RobotConfig cfg;
    cfg.pid.kp = 0.1234567890123;
    cfg.wheel_radius_left_m = 0.0321;
    cfg.deadman_ms = 750;
    RobotConfig back;
    const auto load = robot::decode_params(robot::encode_params(cfg), back);
    EXPECT_TRUE(load.stored);
    EXPECT_TRUE(load.reset.empty());
    for (const auto& p : robot::param_table()) EXPECT_EQ(p.get(back), p.get(cfg)) << p.name;
}

TEST(Params, RangesRefuseNanInfinityAndFractionsOfWholeNumbers) {
    const auto* kp = robot::find_param("pid_kp");
    const auto* dm = robot::find_param("deadman_ms");
    ASSERT_TRUE(kp && dm);
    EXPECT_FALSE(robot::check_value(*kp, 2.0));
    EXPECT_TRUE(robot::check_value(*kp, -0.1));
    EXPECT_TRUE(robot::check_value(*kp, std::nan("")));
    EXPECT_TRUE(robot::check_value(*kp, HUGE_VAL));
    EXPECT_TRUE(robot::check_value(*dm, 10.5));
    EXPECT_EQ(robot::find_param("nope"), nullptr);
}

TEST(Params, AnOlderSchemaKeepsWhatFitsAndResetsWhatChangedOrIsNew) {
    // schema 2 of a firmware where track_width changed its meaning and fault_ms is new
    std::vector<robot::ParamInfo> table = robot::param_table();
    for (auto& p : table)
        if (std::string(p.name) == "track_width") p.since = 2;
    std::vector<robot::ParamInfo> old_table;
    for (const auto& p : table)
        if (std::string(p.name) != "fault_ms") old_table.push_back(p);
    RobotConfig stored;
    stored.pid.kp = 3.0;
    stored.track_width_m = 0.2;
    std::string blob = robot::encode_params(stored, 1, old_table) + "retired_gain 4\npid_ki 1e9\n";
    RobotConfig cfg;
    const auto load = robot::decode_params(blob, cfg, 2, table);
    EXPECT_EQ(load.schema, 1);
    EXPECT_EQ(cfg.pid.kp, 3.0);                      // kept
    EXPECT_EQ(cfg.track_width_m, RobotConfig{}.track_width_m);  // changed meaning: reset
    EXPECT_TRUE(has(load, "track_width (changed)"));
    EXPECT_TRUE(has(load, "fault_ms (new)"));
    EXPECT_TRUE(has(load, "retired_gain (unknown)"));
    EXPECT_EQ(cfg.pid.ki, stored.pid.ki);             // the first pid_ki line wins
}

TEST(Params, ANewerSchemaIsReadForWhatThisFirmwareKnows) {
    RobotConfig stored;
    stored.follower_speed = 0.4;
    const std::string blob = robot::encode_params(stored, 7) + "light_level 3\n";
    RobotConfig cfg;
    const auto load = robot::decode_params(blob, cfg);
    EXPECT_EQ(cfg.follower_speed, 0.4);
    EXPECT_EQ(load.reset, std::vector<std::string>{"light_level (unknown)"});
}

TEST(Params, BrokenBlobsLeaveTheDefaults) {
    for (const std::string& blob : {std::string(""), std::string("garbage\n"), std::string("pathbot-params x\n"),
                                   std::string("pathbot-params 1\n") + std::string(5000, 'a')}) {
        RobotConfig cfg;
        const auto load = robot::decode_params(blob, cfg);
        EXPECT_FALSE(load.error.empty()) << blob.substr(0, 20);
        EXPECT_EQ(cfg.pid.kp, RobotConfig{}.pid.kp);
    }
    RobotConfig cfg;  // each value fits, the set does not: all defaults
    const auto load = robot::decode_params("pathbot-params 1\nbattery_low 10\nbattery_cutoff 11\n", cfg);
    EXPECT_EQ(cfg.battery_low_v, RobotConfig{}.battery_low_v);
    ASSERT_EQ(load.reset.size(), 1u);
}

TEST(ParamCommands, SetTakesEffectAtOnceSaveKeepsItResetForgetsIt) {
    MemoryStorage storage;
    {
        SimRobot r;
        r.bot.set_param_storage(&storage);
        EXPECT_EQ(r.cmd("setParam deadman_ms 150"), "ok");
        EXPECT_EQ(r.bot.deadman_ms(), 150u);
        EXPECT_EQ(r.cmd("setParam track_width 0.2"), "ok");
        EXPECT_EQ(r.cmd("getParam track_width"), "0.200000");
        EXPECT_EQ(r.cmd("saveParams"), "ok");
    }
    SimRobot again;
    again.bot.set_param_storage(&storage);
    EXPECT_EQ(again.cmd("getParam deadman_ms"), "150.000000");
    EXPECT_EQ(again.cmd("paramsInfo"), "schema=1 stored=1 storage=yes reset=none");
    // the deadman it got from storage stops manual motion
    again.cmd("forward");
    again.run_ms(300);
    EXPECT_NE(again.cmd("getStatus").find("reason=deadman"), std::string::npos);
    EXPECT_EQ(again.cmd("resetParams"), "ok");
    EXPECT_FALSE(storage.blob);
    EXPECT_EQ(again.cmd("getParam deadman_ms"), "500.000000");
}

TEST(ParamCommands, ErrorsNameTheProblemAndChangeNothing) {
    SimRobot r;
    r.expect({
        {"setParam pid_kp -1", "error out of range: pid_kp takes 0..1000 %/(rad/s)"},
        {"setParam pid_kp nan", "error bad number: nan"},
        {"setParam gain 1", "error unknown parameter: gain"},
        {"getParam gain", "error unknown parameter: gain"},
        {"setParam pid_kp", "error wrong number of arguments: setParam takes 2"},
        {"setParam battery_cutoff 14", "error out of range: battery_cutoff must be below battery_low"},
        {"saveParams", "error no parameter storage"},
    });
    EXPECT_EQ(r.cmd("getParam pid_kp"), robot::fmt(RobotConfig{}.pid.kp));
    const std::string list = r.cmd("params");
    for (const auto& p : robot::param_table())
        EXPECT_NE(list.find(std::string(p.name) + "="), std::string::npos) << p.name;
}

TEST(ParamCommands, NewGainsReachTheWheelsPid) {
    SimRobot slow, fast;
    ASSERT_EQ(fast.cmd("setParam pid_kp 20"), "ok");
    slow.cmd("setSpeed 8 8");
    fast.cmd("setSpeed 8 8");
    slow.run_ms(100);
    fast.run_ms(100);
    EXPECT_GT(fast.bot.left().duty(), slow.bot.left().duty());
}

TEST(ParamCommands, CalibratedRadiiChangeTheOdometry) {
    SimRobot r;
    ASSERT_EQ(r.cmd("setParam wheel_radius_left 0.034"), "ok");
    r.cmd("setSpeed 6 6");
    for (int i = 0; i < 10; ++i) {
        r.run_ms(100);
        r.cmd("setSpeed 6 6");
    }
    EXPECT_GT(r.bot.pose().theta, 0.01);  // the left wheel is believed bigger: turns to +y
}

TEST(ParamCommands, OtherParametersLeaveTheSessionsManualSpeed) {
    SimRobot r;
    ASSERT_EQ(r.cmd("setWheelRadialSpeed 3"), "ok");
    ASSERT_EQ(r.cmd("setParam pid_kp 2"), "ok");
    EXPECT_NE(r.cmd("getStatus").find("speed=3.000000"), std::string::npos);
    ASSERT_EQ(r.cmd("setParam manual_speed 5"), "ok");
    EXPECT_NE(r.cmd("getStatus").find("speed=5.000000"), std::string::npos);
    ASSERT_EQ(r.cmd("setParam top_speed 4"), "ok");  // and the top speed still bounds it
    EXPECT_NE(r.cmd("getStatus").find("speed=4.000000"), std::string::npos);
}

TEST(ParamCommands, AGeometryFarFromTheHardwaresNeedsConfirmingAndIsLogged) {
    SimRobot r;
    std::vector<std::string> log;
    r.bot.set_log([&log](std::string_view line) { log.emplace_back(line); });
    const double built_in = r.cfg.wheel_radius_left_m;
    // inside the table's 0.005..0.5 m, but a sixth of the wheel the robot has
    EXPECT_EQ(r.cmd("setParam wheel_radius_left 0.005").rfind("error unconfirmed: wheel_radius_left 0.005 m", 0), 0u);
    EXPECT_EQ(r.bot.config().wheel_radius_left_m, built_in);
    EXPECT_EQ(r.cmd("setParam track_width 1.9").rfind("error unconfirmed: track_width", 0), 0u);
    EXPECT_EQ(r.cmd("setParam wheel_radius_left 0.034"), "ok");  // a calibration: near the hardware's
    EXPECT_EQ(r.cmd("confirmParam wheel_radius_left 0.005"), "ok");
    EXPECT_EQ(r.bot.config().wheel_radius_left_m, 0.005);
    EXPECT_EQ(r.cmd("confirmParam wheel_radius_left 0.001").rfind("error out of range", 0), 0u);
    ASSERT_EQ(log.size(), 2u);
    EXPECT_EQ(log[1], "param wheel_radius_left 0.034 -> 0.005 (confirmed)");
    EXPECT_EQ(r.cmd("setParam pid_kp 5"), "ok");  // other parameters need no confirming
}

TEST(ParamCommands, AGeometryCannotChangeWhileTheRobotMoves) {
    SimRobot r;
    r.expect({{"setSpeed 6 6", "ok"}});
    r.run_ms(100);
    r.expect({
        {"setParam wheel_radius_left 0.033", "error busy: wheel_radius_left cannot change while the robot moves"},
        {"confirmParam track_width 0.2", "error busy: track_width cannot change while the robot moves"},
        {"setParam pid_kp 5", "ok"},  // a gain may be tuned while it drives
        {"stop", "ok"},
    });
    r.run_ms(1000);  // the wheels stand again
    EXPECT_EQ(r.cmd("setParam wheel_radius_left 0.033"), "ok");
}

TEST(ParamCommands, SavesAreOnlyOfChangesAndAtMostOnceASecond) {
    class CountingStorage : public MemoryStorage {
    public:
        int writes = 0;
        bool write(const std::string& b) override { return ++writes, MemoryStorage::write(b); }
    } storage;
    SimRobot r;
    r.bot.set_param_storage(&storage);
    EXPECT_EQ(r.cmd("setParam pid_kp 5"), "ok");
    EXPECT_EQ(r.cmd("saveParams"), "ok");
    for (int i = 0; i < 100; ++i) EXPECT_EQ(r.cmd("saveParams"), "ok");  // unchanged: nothing written
    EXPECT_EQ(storage.writes, 1);
    EXPECT_EQ(r.cmd("setParam pid_kp 6"), "ok");
    EXPECT_EQ(r.cmd("saveParams"), "error busy: the parameters were saved less than 1 s ago");
    r.run_ms(1000);
    EXPECT_EQ(r.cmd("saveParams"), "ok");
    EXPECT_EQ(storage.writes, 2);
    SimRobot again;  // what is stored is known at boot: saving it again writes nothing
    again.bot.set_param_storage(&storage);
    EXPECT_EQ(again.cmd("saveParams"), "ok");
    EXPECT_EQ(storage.writes, 2);
}
