// cpsdrive::host::can bus interface helpers (host/include/cpsdrive/host/can/bus.hpp).
#include "cpsdrive/host/can/bus.hpp"

#include <memory>
#include <utility>
#include <variant>

#include "cpsdrive/host/can/fw_frame.hpp"

namespace cpsdrive::host::can {

bool passes(const filter& f, const frame& fr) noexcept {
  bool match = (fr.id & f.mask) == (f.id & f.mask);
  if (f.match_kind) match = match && fr.extended == f.extended;
  return f.invert ? !match : match;
}

bool passes_any(std::span<const filter> filters, const frame& fr) noexcept {
  if (filters.empty()) return true;
  for (const filter& f : filters) {
    if (passes(f, fr)) return true;
  }
  return false;
}

namespace {

struct receive_loop : std::enable_shared_from_this<receive_loop> {
  bus& source;
  std::function<bool(const frame&)> on_frame;
  std::function<void(const boost::system::error_code&)> done;
  receive_loop(bus& b, std::function<bool(const frame&)> f,
               std::function<void(const boost::system::error_code&)> d)
      : source(b), on_frame(std::move(f)), done(std::move(d)) {}
  void next() {
    // The handler owns the loop (shared_ptr): it lives exactly as long as a receive is pending.
    source.async_receive([self = shared_from_this()](const boost::system::error_code& ec, const frame& f) {
      if (ec) {
        if (self->done) self->done(ec);
        return;
      }
      if (!self->on_frame(f)) {
        if (self->done) self->done({});
        return;
      }
      self->next();
    });
  }
};

class category : public boost::system::error_category {
 public:
  const char* name() const noexcept override { return "cpsdrive.can"; }
  std::string message(int ev) const override {
    switch (static_cast<bus_errc>(ev)) {
      case bus_errc::malformed_frame:
        return "malformed CAN frame";
      case bus_errc::bus_off:
        return "CAN controller is bus-off";
      case bus_errc::queue_full:
        return "CAN transmit queue full (retries exhausted)";
      case bus_errc::closed:
        return "CAN bus closed";
    }
    return "unknown CAN error";
  }
};

}  // namespace

void receive_each(bus& b, std::function<bool(const frame&)> on_frame,
                  std::function<void(const boost::system::error_code&)> done) {
  std::make_shared<receive_loop>(b, std::move(on_frame), std::move(done))->next();
}

void receive_each_message(bus& b, message_handler on_message, other_frame_handler on_other,
                          std::function<void(const boost::system::error_code&)> done) {
  receive_each(
      b,
      [on_message = std::move(on_message), on_other = std::move(on_other)](const frame& f) {
        auto converted = to_fw_frame(f);
        if (const auto* message = std::get_if<fw::can_frame>(&converted))
          return on_message(*message, f.timestamp);
        return on_other ? on_other(f, std::get<std::string>(converted)) : true;
      },
      std::move(done));
}

const boost::system::error_category& bus_category() noexcept {
  static const category c;
  return c;
}

boost::system::error_code make_error_code(bus_errc e) noexcept {
  return {static_cast<int>(e), bus_category()};
}

}  // namespace cpsdrive::host::can
