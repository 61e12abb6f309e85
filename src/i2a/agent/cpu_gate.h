// Bounds how many episodes do CPU work at once while others wait on a remote program writer:
// a bench against a server that answers in seconds runs more episodes than cores, and each
// gives its slot back while it waits for an answer.
//
//   auto gate = std::make_shared<agent::CpuGate>(2);
//   agent::CpuGate::Slot slot(gate.get());   // held for the episode's CPU work
//   { agent::CpuGate::Away away(slot);  writer.Write(request); }   // given back while waiting
#pragma once

#include <semaphore>

namespace i2a::agent {

class CpuGate {
 public:
  explicit CpuGate(int slots) : free_(slots) {}

  // a slot held for its lifetime (nothing when the gate is null)
  class Slot {
   public:
    explicit Slot(CpuGate* gate) : gate_(gate) { Take(); }
    ~Slot() { Give(); }
    Slot(const Slot&) = delete;
    Slot& operator=(const Slot&) = delete;
    void Take() {
      if (gate_) gate_->free_.acquire();
    }
    void Give() {
      if (gate_) gate_->free_.release();
    }

   private:
    CpuGate* gate_;
  };

  // the slot given back for its lifetime
  class Away {
   public:
    explicit Away(Slot& slot) : slot_(slot) { slot_.Give(); }
    ~Away() { slot_.Take(); }
    Away(const Away&) = delete;
    Away& operator=(const Away&) = delete;

   private:
    Slot& slot_;
  };

 private:
  std::counting_semaphore<1024> free_;
};

}  // namespace i2a::agent
