// robot-sim's hardware, modelled on the thesis robot: a 4S Li-ion pack, an L298N whose
// inputs get the firmware's LEDC duties, two 1:50 geared DC motors, and Hall encoders with
// channel A only on the motor shafts. Time is simulated; it advances only through
// SimWorld::advance(). The HAL side (duties, pulses, clock, pose) may be used from another
// thread than the one that advances the physics.
#pragma once

#include <atomic>
#include <memory>
#include <cstdint>
#include <mutex>
#include <random>

#include "robot_core/battery.hpp"
#include "robot_core/bridge.hpp"
#include "robot_core/config.hpp"
#include "robot_core/hal.hpp"
#include "robot_core/odometry.hpp"
#include "robot_core/single_channel_encoder.hpp"
#include "sim_lidar.hpp"
#include "world_map.hpp"

namespace sim {

struct MotorParams {
    double pack_v = 16.8;             // 4S Li-ion, full: the supply when no SimBattery is given
    double bridge_drop_v = 2.0;       // L298N: two saturated Darlington stages at load
    double motor_rad_per_volt = 80.0; // motor-shaft rad/s per volt above friction, no load
    double friction_v = 0.8;          // below this the motor does not turn
    double time_constant = 0.06;      // s, first-order response of motor and load
    double noise = 0.01;              // relative speed noise
    double slip = 0.003;              // relative slip of wheel travel on the floor
    double armature_ohm = 3.0;        // winding resistance: current = (V - back-EMF) / R
};

// The thesis's 4S Li-ion pack: open-circuit voltage from the charge (a Li-ion cell's curve),
// an internal resistance that makes it sag under the motors' current, and discharge by the
// charge drawn. Stepped by the physics thread; read and set from any thread.
struct PackParams {
    int cells = 4;
    double capacity_ah = 2.6;         // 18650 cells, 2600 mAh
    double internal_ohm = 0.15;       // the pack, wiring and connectors
    double idle_a = 0.12;             // ESP32 with Wi-Fi, regulators, LEDs
};

class SimBattery : public robot::BatterySensor {
public:
    explicit SimBattery(PackParams p = {});
    double volts() override { return terminal(); }             // what the ADC would see
    double terminal() const { return terminal_.load(); }
    double open_circuit() const;
    double current() const { return current_.load(); }
    double charge() const { return soc_.load(); }              // 0..1
    void set_open_circuit(double v);                           // simBattery V
    void step(double amps, double dt);                         // physics thread

private:
    PackParams p_;
    std::atomic<double> soc_{1.0};
    std::atomic<double> current_{0.0};
    std::atomic<double> terminal_{0.0};
};


// The simulated robot is wired the way its configuration says: on the thesis robot (inverted
// PWM, nothing reversed) the wheel turns forward when OUT1 is below OUT2; each reversal or
// a non-inverted PWM swaps the motor's leads.
int lead_sign(const robot::BridgeConfig& b);

// A first-order geared DC motor driven through the L298N by the two input duties.
class SimMotor : public robot::MotorOutput {
public:
    SimMotor(MotorParams p, robot::BridgeConfig bridge, double gear_ratio,
             const SimBattery* pack = nullptr)
        : p_(p), bridge_cfg_(bridge), gear_(gear_ratio), lead_(lead_sign(bridge)), pack_(pack) {}
    void set_duty(double duty) override { duty_.store(duty); }
    // What the L298N inputs get now (the watchdog may have zeroed it behind the core's back).
    robot::BridgeDuty bridge() const { return robot::bridge_duty(duty_.load(), bridge_cfg_); }
    void force_stop() { duty_.store(0.0); }  // the watchdog, from the physics thread
    double volts() const;  // average voltage across the motor, forward positive
    // Advance dt seconds; returns the motor shaft's rotation in radians over that time.
    double advance(double dt, std::mt19937& rng);
    double wheel_speed() const { return omega_ * gear_; }
    double supply_amps() const;  // what the motor draws from the pack now
    double bridge_supply() const;  // the L298N's output swing: the pack minus its drop

private:
    MotorParams p_;
    robot::BridgeConfig bridge_cfg_;
    double gear_;
    int lead_;
    const SimBattery* pack_;
    std::atomic<double> duty_{0.0};
    double omega_ = 0.0;  // motor shaft, rad/s (physics thread only)
};

// Channel A of a Hall encoder on the motor shaft: it counts falling edges either way round.
// It also keeps the signed count that channels A and B together give (SimQuadrature).
class SimPulses : public robot::PulseCounter {
public:
    explicit SimPulses(int32_t pulses_per_rev) : ppr_(pulses_per_rev) {}
    void turn(double motor_radians);
    int64_t pulses() override { return pulses_.load(); }
    int64_t signed_count() const { return signed_.load(); }

private:
    int32_t ppr_;
    double angle_ = 0.0;
    std::atomic<int64_t> pulses_{0};
    std::atomic<int64_t> signed_{0};
};

// Channels A and B: a signed count of A's edges, as the ESP32's PcntQuadrature counts them.
class SimQuadrature : public robot::Encoder {
public:
    explicit SimQuadrature(const SimPulses& shaft) : shaft_(shaft) {}
    int64_t count() override { return shaft_.signed_count(); }

private:
    const SimPulses& shaft_;
};

// The faults robot-sim can inject (simFault, docs/PROTOCOL.md): index 0 left, 1 right.
struct SimFaults {
    std::atomic<bool> dead[2] = {false, false};      // the encoder gives no pulses
    std::atomic<bool> reversed[2] = {false, false};  // it counts the other way round
    std::atomic<double> radius[2] = {1.0, 1.0};      // the true radius is this times the configured one
    std::atomic<double> track{1.0};                  // the true track is this times the configured one
    std::atomic<double> slip{0.0};                   // share of the wheels' travel lost on the floor
    std::atomic<bool> lidar_stopped{false};          // the lidar's head stops turning
    std::atomic<bool> lidar_noise{false};            // bytes flipped on the lidar's UART
    void clear();
};

// How the true robot differs from its configuration before anyone calibrates it: the two
// tyres 0.5 % apart (UMBmark's type A) and the wheels' contact points 1.5 % wider apart than
// measured (type B). robot-sim --ideal-wheels: none. simFault radius/track multiply on top.
struct WheelErrors {
    double radius[2] = {1.0025, 0.9975};
    double track = 1.015;
    static WheelErrors none() { return {{1.0, 1.0}, 1.0}; }
};

// An MPU-6050's z axis on the robot: the true yaw rate averaged since the last read, plus a
// zero-rate bias and white noise, as the I2C read at each control step would give it.
class SimGyro : public robot::RateGyro {
public:
    SimGyro(double bias_rad_s, double noise_rad_s, uint32_t seed)
        : bias_(bias_rad_s), noise_(noise_rad_s), rng_(seed) {}
    void turn(double dtheta, double dt);  // physics thread
    bool rate(double& rad_s) override;    // the core's thread

private:
    double bias_, noise_;
    std::mt19937 rng_;
    std::mutex mutex_;
    double turned_ = 0.0, elapsed_ = 0.0;
};

class SimClock : public robot::Clock {
public:
    uint64_t now_us() override { return now_us_.load(); }
    void advance_us(uint64_t us) { now_us_ += us; }

private:
    std::atomic<uint64_t> now_us_{1'000'000};
};

robot::BridgeConfig left_bridge(const robot::RobotConfig& cfg);
robot::BridgeConfig right_bridge(const robot::RobotConfig& cfg);

class SimWorld {
public:
    SimWorld(const robot::RobotConfig& cfg, MotorParams p, uint32_t seed, WheelErrors errors = {});
    // Integrate the physics for dt_us microseconds of simulated time (1 ms sub-steps).
    void advance(uint64_t dt_us);
    robot::Pose true_pose() const { std::lock_guard<std::mutex> l(pose_mutex_); return pose_; }
    // A new place (setPose): a contact counted at the old one, not yet reported, is dropped.
    void set_true_pose(const robot::Pose& p) {
        std::lock_guard<std::mutex> l(pose_mutex_);
        pose_ = p;
        touching_ = false;
        collisions_ = 0;
    }
    // The true world and the robot's disc: a move that would touch a wall does not happen.
    // The world may be replaced at any time (simMapEnd); readers keep the one they got.
    void set_world(std::shared_ptr<const WorldMap> world, double radius_m) {
        std::lock_guard<std::mutex> l(pose_mutex_);
        world_ = std::move(world);
        radius_ = radius_m;
    }
    std::shared_ptr<const WorldMap> world() const { std::lock_guard<std::mutex> l(pose_mutex_); return world_; }
    double radius() const { std::lock_guard<std::mutex> l(pose_mutex_); return radius_; }
    int take_collisions() { return collisions_.exchange(0); }  // new contacts since last asked

    SimBattery battery;
    SimMotor left_motor, right_motor;
    SimPulses left_pulses, right_pulses;
    robot::SingleChannelEncoder left_encoder{left_pulses}, right_encoder{right_pulses};
    SimQuadrature left_quadrature{left_pulses}, right_quadrature{right_pulses};  // robot-sim --encoder ab
    SimClock clock;
    SimFaults faults;
    SimLidar lidar;
    SimGyro gyro{0.02, 0.003, 11};  // 1.1 °/s of bias: an uncalibrated MEMS gyro
    const WheelErrors errors;

private:
    void turn_encoders(double motor_left, double motor_right);
    const robot::RobotConfig& cfg_;
    MotorParams p_;
    std::mt19937 rng_;
    mutable std::mutex pose_mutex_;  // the physics thread moves the body, commands read it
    robot::Pose pose_{};
    std::shared_ptr<const WorldMap> world_;
    double radius_ = 0.0;
    bool touching_ = false;             // under pose_mutex_
    std::atomic<int> collisions_{0};
};

// robot-sim's stand-in for a localization system: every interval of simulated time, the
// true pose with Gaussian noise of sigma metres (and sigma / 0.5 m radians of heading, as a
// camera or two beacons half a metre apart would see it). interval 0: none.
class SimPositionFix : public robot::PositionFix {
public:
    SimPositionFix(const SimWorld& world, double interval_s, double sigma_m, uint32_t seed)
        : world_(world), interval_us_(static_cast<uint64_t>(interval_s * 1e6)), sigma_(sigma_m), rng_(seed) {}
    bool take(uint64_t now_us, double& x, double& y, double& theta) override;
    uint64_t fixes() const { return fixes_; }

private:
    const SimWorld& world_;
    uint64_t interval_us_;
    double sigma_;
    std::mt19937 rng_;
    uint64_t next_us_ = 0;
    uint64_t fixes_ = 0;
};

}  // namespace sim
