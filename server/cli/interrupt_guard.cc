#include "server/cli/interrupt_guard.h"

#include <atomic>

namespace slopesph::cli {
namespace {

std::atomic<CancelToken*> interrupt_target{nullptr};

extern "C" void cancel_on_signal(int /*signal*/) {
  if (CancelToken* token = interrupt_target.load()) token->cancel();
}

}  // namespace

InterruptGuard::InterruptGuard(CancelToken& token) {
  interrupt_target.store(&token);
  struct sigaction action {};
  action.sa_handler = cancel_on_signal;
  sigemptyset(&action.sa_mask);
  ::sigaction(SIGINT, &action, &previous_int_);
  ::sigaction(SIGTERM, &action, &previous_term_);
}

InterruptGuard::~InterruptGuard() {
  ::sigaction(SIGINT, &previous_int_, nullptr);
  ::sigaction(SIGTERM, &previous_term_, nullptr);
  interrupt_target.store(nullptr);
}

}  // namespace slopesph::cli
