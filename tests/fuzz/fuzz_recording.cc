// A `synth kinematics --recording` table: parsed, its samples read, their
// integrity checked, gaps filled, and the inverse model run on them.
#include "fuzz_common.h"
#include "problems/sensing/pedalling_motion.h"
#include "problems/sensing/recording.h"
#include "synth/io/csv_table.h"
#include "synth/commands/kinematics_command.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return synth::fuzz::expect_input_errors_only([&] {
    const synth::CsvTable t = synth::parse_csv_table(synth::fuzz::text(data, size), "fuzz");
    std::vector<synth::problems::RecordingSample> s = synth::recording_samples(t, 2048, "fuzz");
    synth::problems::IntegrityOptions io;
    const std::vector<synth::problems::IntegrityIssue> issues = synth::problems::check_integrity(s, io);
    if (!issues.empty()) s = synth::problems::fill_gaps(s, issues, io);
    const synth::geometry::AccelParams p =
        synth::problems::thesis_setup(0.20, synth::problems::MotionMode::kThesis).params;
    synth::problems::process_recording(p, s, 0.1);
  });
}
