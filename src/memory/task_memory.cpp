#include "memory/task_memory.h"

#include <algorithm>

namespace star::memory {

TaskWorkingMemory::TaskWorkingMemory(int capacity) : slots_(static_cast<size_t>(std::max(1, capacity))) {}

void TaskWorkingMemory::push(const Blackboard& bb) {
  slots_[head_].assign(bb);
  head_ = (head_ + 1) % capacity();
  size_ = std::min(size_ + 1, capacity());
}

const Blackboard& TaskWorkingMemory::at(int age) const {
  const int cap = capacity();
  return slots_[((head_ - 1 - age) % cap + cap) % cap];
}

}  // namespace star::memory
