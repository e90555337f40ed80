#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "memory/blackboard.h"
#include "memory/fixation_history.h"
#include "memory/method_store.h"
#include "memory/notepad.h"
#include "memory/task_memory.h"

using namespace star::memory;
using star::Status;

TEST(FixationHistory, DecaysEachFrame) {
  FixationHistoryMap fhm;
  ASSERT_TRUE(fhm.init(FixationHistoryDef{960, 320, 8, 40, 0.8f}).is_ok());
  fhm.add_fixation(300, 160);
  EXPECT_FLOAT_EQ(fhm.value(300, 160), 1.0f);
  EXPECT_FLOAT_EQ(fhm.value(330, 160), 1.0f);   // inside the 40 px disc
  EXPECT_FLOAT_EQ(fhm.value(400, 160), 0.0f);   // outside
  for (int i = 0; i < 5; ++i) fhm.decay();
  EXPECT_NEAR(fhm.value(300, 160), std::pow(0.8, 5), 1e-6);
  EXPECT_NEAR(fhm.inhibition(300, 160), std::pow(0.8, 5), 1e-6);
  // A program may override inhibition of return.
  fhm.set_inhibition(false);
  EXPECT_FLOAT_EQ(fhm.inhibition(300, 160), 0.0f);
  EXPECT_GT(fhm.value(300, 160), 0.0f);
  // A new fixation refreshes to 1.
  fhm.add_fixation(300, 160);
  EXPECT_FLOAT_EQ(fhm.value(300, 160), 1.0f);
}

TEST(FixationHistory, ShiftsWithTheScroll) {
  FixationHistoryMap fhm;
  ASSERT_TRUE(fhm.init(FixationHistoryDef{960, 320, 8, 4, 1.0f}).is_ok());
  fhm.add_fixation(500, 100);
  for (int i = 0; i < 10; ++i) fhm.shift(-10);  // 100 px left in steps that are not whole cells
  EXPECT_FLOAT_EQ(fhm.value(500, 100), 0.0f);
  EXPECT_FLOAT_EQ(fhm.value(400, 100), 1.0f);
}

TEST(FixationHistory, RejectsBadDefinitions) {
  FixationHistoryMap fhm;
  Status s = fhm.init(FixationHistoryDef{960, 320, 8, 40, 1.5f});
  ASSERT_FALSE(s.is_ok());
  EXPECT_NE(s.message().find("decay"), std::string::npos);
}

TEST(TaskWorkingMemory, RingKeepsTheLastTen) {
  TaskWorkingMemory twm(10);
  Blackboard bb;
  for (int i = 0; i < 25; ++i) {
    bb.clear();
    bb.frame_index = i;
    bb.detections.push_back(star::vision::Detection{1, static_cast<float>(i), 0, 1, 5});
    twm.push(bb);
    EXPECT_EQ(twm.size(), std::min(i + 1, 10));
  }
  for (int age = 0; age < 10; ++age) {
    EXPECT_EQ(twm.at(age).frame_index, 24 - age);
    ASSERT_EQ(twm.at(age).detections.size(), 1u);
    EXPECT_FLOAT_EQ(twm.at(age).detections[0].x, 24.0f - age);
  }
}

TEST(TaskWorkingMemory, PushDoesNotReallocateAfterWarmUp) {
  TaskWorkingMemory twm(10);
  Blackboard bb;
  for (int i = 0; i < 10; ++i) bb.lines.push_back({0, 0, 100, 0});
  for (int i = 0; i < 10; ++i) twm.push(bb);
  const void* before = twm.at(3).lines.data();
  for (int i = 0; i < 10; ++i) twm.push(bb);  // every slot overwritten once more
  EXPECT_EQ(twm.at(3).lines.data(), before);
}

TEST(Notepad, VariablesTimersAndReset) {
  ActiveScriptNotepad np;
  int a = np.define("count", Value::integer(3));
  int b = np.define("ratio", Value::number(0.5));
  EXPECT_EQ(np.find("count"), a);
  EXPECT_EQ(np.find("ratio"), b);
  EXPECT_EQ(np.find("nothing"), -1);
  np.var(a) = Value::integer(7);
  int t = np.define_timer("hold");
  np.start_timer(t, 1.0, 0.25);
  EXPECT_FALSE(np.timer_expired(t, 1.2));
  EXPECT_TRUE(np.timer_expired(t, 1.25));
  np.key.down = true;
  np.objects.push_back(TrackedObject{});
  np.reset();
  EXPECT_EQ(np.var(a).i, 3);  // back to the initial value
  EXPECT_FALSE(np.timer_expired(t, 5.0));
  EXPECT_FALSE(np.key.down);
  EXPECT_TRUE(np.objects.empty());
}

TEST(MethodStore, FetchesByTaskName) {
  namespace fs = std::filesystem;
  fs::path dir = fs::temp_directory_path() / "star_method_store_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "a.yaml") << "task: canabalt\nframe: []\n";
  std::ofstream(dir / "plain.yaml") << "frame: []\n";
  std::ofstream(dir / "ignored.txt") << "task: nope\n";
  MethodStore store;
  ASSERT_TRUE(store.open(dir.string()).is_ok());
  auto a = store.fetch("canabalt");
  ASSERT_TRUE(a.is_ok()) << a.message();
  EXPECT_NE(a->text.find("task: canabalt"), std::string::npos);
  EXPECT_TRUE(store.fetch("plain").is_ok());  // no task key: the file name
  auto missing = store.fetch("unicorn");
  ASSERT_FALSE(missing.is_ok());
  EXPECT_NE(missing.message().find("no program for task 'unicorn'"), std::string::npos);
  EXPECT_NE(missing.message().find("canabalt"), std::string::npos);
  EXPECT_FALSE(store.open((dir / "missing").string()).is_ok());
  fs::remove_all(dir);
}

TEST(MethodStore, FindsTheRealRooftopProgram) {
  MethodStore store;
  ASSERT_TRUE(store.open(STAR_SOURCE_DIR "/data/programs").is_ok());
  EXPECT_TRUE(store.fetch("rooftop").is_ok());
}
