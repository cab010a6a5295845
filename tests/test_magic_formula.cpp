#include <gtest/gtest.h>
#include "tyre/magic_formula.h"
#include "io/tir_reader.h"
TEST(Smoke, Loads) { auto p = lksim::LoadTir(LKSIM_SOURCE_DIR "/assets/tyres/pacejka2006_205_60R15.tir"); EXPECT_GT(p.FNOMIN, 0); }
