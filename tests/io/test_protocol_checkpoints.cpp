// The checkpoint schema of the protocols' parameters: each write/read pair is symmetric, the
// field names are those checkpoints on disk already carry, and a missing field is an error
// naming the checkpoint and the field.
#include <gtest/gtest.h>

#include "engine/errors.hpp"
#include "storage/protocol_checkpoints.hpp"

namespace jam::io {
namespace {

TEST(ProtocolCheckpoints, ShearRoundTrips) {
    ShearParams p;
    p.schedule.gamma_max = 0.7;
    p.schedule.dgamma_first = 1e-9;
    p.schedule.gamma_switch = 2e-3;
    p.schedule.dgamma_max = 5e-4;
    p.schedule.per_decade = 7;
    p.schedule.fixed_dgamma = 3e-4;
    p.schedule.amplitude = 0.01;
    p.schedule.cycles = 3;
    p.pressure = 0.02;
    p.frame_every = 4;
    Checkpoint ck;
    put_shear(p, 123, ck);
    EXPECT_EQ(ck.protocol, "shear");
    const ShearParams q = get_shear(ck, "here");
    EXPECT_EQ(q.schedule.gamma_max, 0.7);
    EXPECT_EQ(q.schedule.dgamma_first, 1e-9);
    EXPECT_EQ(q.schedule.gamma_switch, 2e-3);
    EXPECT_EQ(q.schedule.dgamma_max, 5e-4);
    EXPECT_EQ(q.schedule.per_decade, 7);
    ASSERT_TRUE(q.schedule.fixed_dgamma);
    EXPECT_EQ(*q.schedule.fixed_dgamma, 3e-4);
    EXPECT_EQ(q.schedule.amplitude, 0.01);
    EXPECT_EQ(q.schedule.cycles, 3);
    ASSERT_TRUE(q.pressure);
    EXPECT_EQ(*q.pressure, 0.02);
    EXPECT_EQ(q.frame_every, 4);
    EXPECT_EQ(q.start_step, 123);
    // Optional fields stay unset when they were.
    Checkpoint plain;
    put_shear(ShearParams{}, 0, plain);
    EXPECT_FALSE(get_shear(plain, "here").schedule.fixed_dgamma);
    EXPECT_FALSE(get_shear(plain, "here").pressure);
}

TEST(ProtocolCheckpoints, ShearReadsTheFieldsCheckpointsOnDiskCarry) {
    Checkpoint ck;  // as the console wrote them before the schema had a home of its own
    ck.protocol = "shear";
    ck.numbers = {{"gamma_max", 1.0},     {"dgamma_first", 1e-7}, {"gamma_switch", 1e-3},
                  {"dgamma_max", 1e-3},   {"amplitude", 0.0},     {"setting.ftol", 1e-14}};
    ck.integers = {{"per_decade", 10}, {"cycles", 1}, {"frame_every", 1}, {"step", 42}};
    const ShearParams p = get_shear(ck, "old");
    EXPECT_EQ(p.start_step, 42);
    EXPECT_EQ(p.schedule.gamma_max, 1.0);
    ck.integers.erase("per_decade");
    try {
        get_shear(ck, "shear continue: checkpoint x.ckpt");
        ADD_FAILURE() << "a missing field must be refused";
    } catch (const InputError& e) {
        EXPECT_STREQ(e.what(), "shear continue: checkpoint x.ckpt lacks 'per_decade'");
    }
}

TEST(ProtocolCheckpoints, TrainingRoundTripsWithItsState) {
    TrainingParams p;
    p.phi_max = 0.95;
    p.dphi_up = 2e-4;
    p.dphi_down = 3e-4;
    p.dphi_fine = 4e-6;
    p.u_fine = 5e-8;
    p.u_jam = 6e-16;
    p.stabilize = false;
    p.frame_every = 9;
    TrainingState st;
    st.step = 2;
    st.compressing = false;
    st.k = 11;
    st.phi0 = 0.84;
    st.phi = 0.9;
    st.phi_top = 0.95;
    st.iterations = 777;
    st.newton_solves = 55;
    st.curve = {{0.84, 1e-3, 0.1, 0.01, 100, true}, {0.9, 2e-3, 0.2, 0.02, 200, false}};
    Checkpoint ck;
    put_training(p, st, ck);
    EXPECT_EQ(ck.protocol, "train");
    const TrainingParams q = get_training(ck, "here");
    EXPECT_EQ(q.phi_max, 0.95);
    EXPECT_EQ(q.dphi_up, 2e-4);
    EXPECT_EQ(q.dphi_down, 3e-4);
    EXPECT_EQ(q.dphi_fine, 4e-6);
    EXPECT_EQ(q.u_fine, 5e-8);
    EXPECT_EQ(q.u_jam, 6e-16);
    EXPECT_FALSE(q.stabilize);
    EXPECT_EQ(q.frame_every, 9);
    ASSERT_TRUE(q.resume);
    EXPECT_EQ(q.resume->step, 2);
    EXPECT_FALSE(q.resume->compressing);
    EXPECT_EQ(q.resume->k, 11);
    EXPECT_EQ(q.resume->phi0, 0.84);
    EXPECT_EQ(q.resume->phi, 0.9);
    EXPECT_EQ(q.resume->phi_top, 0.95);
    EXPECT_EQ(q.resume->iterations, 777);
    EXPECT_EQ(q.resume->newton_solves, 55);
    ASSERT_EQ(q.resume->curve.size(), 2u);
    EXPECT_EQ(q.resume->curve[1].phi, 0.9);
    EXPECT_EQ(q.resume->curve[1].iterations, 200);
    EXPECT_TRUE(q.resume->curve[0].compressing);
    EXPECT_FALSE(q.resume->curve[1].compressing);
    // A checkpoint written before the Newton count was kept still loads, counting from 0.
    ck.integers.erase("newton_solves");
    EXPECT_EQ(get_training(ck, "here").resume->newton_solves, 0);
    // A curve that does not match the step count is refused.
    ck.integers["step"] = 3;
    EXPECT_THROW(get_training(ck, "here"), InputError);
}

}  // namespace
}  // namespace jam::io
