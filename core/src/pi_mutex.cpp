#include "pbs/core/pi_mutex.h"

#include <cerrno>
#include <system_error>

namespace pbs {

PiMutex::PiMutex() {
  pthread_mutexattr_t a;
  pthread_mutexattr_init(&a);
  inherits_ = pthread_mutexattr_setprotocol(&a, PTHREAD_PRIO_INHERIT) == 0;
  int e = pthread_mutex_init(&m_, &a);
  if (e != 0 && inherits_) {  // the protocol refused at init: an ordinary mutex, not none
    inherits_ = false;
    pthread_mutexattr_setprotocol(&a, PTHREAD_PRIO_NONE);
    e = pthread_mutex_init(&m_, &a);
  }
  pthread_mutexattr_destroy(&a);
  if (e != 0) throw std::system_error(e, std::generic_category(), "pthread_mutex_init");
}

PiMutex::~PiMutex() {
  pthread_mutex_destroy(&m_);
}

void PiMutex::lock() {
  const int e = pthread_mutex_lock(&m_);
  if (e != 0) throw std::system_error(e, std::generic_category(), "pthread_mutex_lock");
}

void PiMutex::unlock() {
  pthread_mutex_unlock(&m_);
}

bool PiMutex::try_lock() {
  const int e = pthread_mutex_trylock(&m_);
  if (e == 0) return true;
  if (e == EBUSY) return false;
  throw std::system_error(e, std::generic_category(), "pthread_mutex_trylock");
}

}  // namespace pbs
