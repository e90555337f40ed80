// tWM record ring: the blackboards of the last N frames (the paper keeps 10).
// Each new frame overwrites the oldest record; slots are preallocated, so a
// push copies into existing storage.
#pragma once
#include <vector>

#include "memory/blackboard.h"

namespace star::memory {

class TaskWorkingMemory {
 public:
  explicit TaskWorkingMemory(int capacity = 10);
  int capacity() const { return static_cast<int>(slots_.size()); }
  int size() const { return size_; }
  void clear() { size_ = 0; head_ = 0; }
  void push(const Blackboard& bb);
  // age 0 is the newest record, age size()-1 the oldest. Precondition: age < size().
  const Blackboard& at(int age) const;

 private:
  std::vector<Blackboard> slots_;
  int head_ = 0;  // where the next push goes
  int size_ = 0;
};

}  // namespace star::memory
