// cpsdrive::fw register-level driver of the DDQN accelerator's control block, in the shape of the
// drivers Vitis HLS generates for an ap_ctrl_hs IP (XTop_Start, XTop_IsDone, XTop_Set_<arg>, ...): one
// function per register field, no policy. ddqn_accel.h builds the firmware's operations on it.
// Freestanding; registers through hal only.
#pragma once

#include <stdint.h>

#include "cpsdrive/fw/drivers/xddqn_top_hw.h"
#include "cpsdrive/fw/hal/mmio.h"

namespace cpsdrive::fw {

struct XDdqn_top {
  uint32_t Control_BaseAddress;
  uint32_t IsReady;  // 0x11111111 once initialised, as the generated drivers mark it
};

inline void XDdqn_top_Initialize(XDdqn_top* inst, uint32_t base) {
  inst->Control_BaseAddress = base;
  inst->IsReady = 0x11111111u;
}
inline uint32_t XDdqn_top_ReadReg(const XDdqn_top* inst, uint32_t off) {
  return hal::read32(inst->Control_BaseAddress + off);
}
inline void XDdqn_top_WriteReg(const XDdqn_top* inst, uint32_t off, uint32_t v) {
  hal::write32(inst->Control_BaseAddress + off, v);
}

// Start keeps auto_restart as it is (a read-modify-write of bit 7 only).
inline void XDdqn_top_Start(const XDdqn_top* inst) {
  const uint32_t keep = XDdqn_top_ReadReg(inst, xddqn_ctrl) & xddqn_ctrl_auto_restart;
  XDdqn_top_WriteReg(inst, xddqn_ctrl, keep | xddqn_ctrl_ap_start);
}
// ap_done and ap_ready clear when the control register is read: each read reports them once.
inline uint32_t XDdqn_top_IsDone(const XDdqn_top* inst) {
  return (XDdqn_top_ReadReg(inst, xddqn_ctrl) >> 1) & 1u;
}
inline uint32_t XDdqn_top_IsIdle(const XDdqn_top* inst) {
  return (XDdqn_top_ReadReg(inst, xddqn_ctrl) >> 2) & 1u;
}
inline uint32_t XDdqn_top_IsReady(const XDdqn_top* inst) {
  // ap_start stays high until the core accepts the inputs: ready for new inputs when it is low.
  return !(XDdqn_top_ReadReg(inst, xddqn_ctrl) & xddqn_ctrl_ap_start);
}
inline void XDdqn_top_EnableAutoRestart(const XDdqn_top* inst) {
  XDdqn_top_WriteReg(inst, xddqn_ctrl, xddqn_ctrl_auto_restart);
}
inline void XDdqn_top_DisableAutoRestart(const XDdqn_top* inst) {
  XDdqn_top_WriteReg(inst, xddqn_ctrl, 0);
}

inline void XDdqn_top_Set_op(const XDdqn_top* inst, uint32_t v) {
  XDdqn_top_WriteReg(inst, xddqn_op, v);
}
inline void XDdqn_top_Set_batch_size(const XDdqn_top* inst, uint32_t v) {
  XDdqn_top_WriteReg(inst, xddqn_batch_size, v);
}
inline void XDdqn_top_Set_weight_image(const XDdqn_top* inst, uint32_t bus_addr) {
  XDdqn_top_WriteReg(inst, xddqn_weight_image, bus_addr);
}
inline void XDdqn_top_Set_weight_words(const XDdqn_top* inst, uint32_t v) {
  XDdqn_top_WriteReg(inst, xddqn_weight_words, v);
}
inline uint32_t XDdqn_top_Get_action_out(const XDdqn_top* inst) {
  return XDdqn_top_ReadReg(inst, xddqn_action_out);
}
inline uint32_t XDdqn_top_Get_action_out_vld(const XDdqn_top* inst) {
  return XDdqn_top_ReadReg(inst, xddqn_action_out_ctrl) & xddqn_ap_vld;
}
inline uint32_t XDdqn_top_Get_status_out(const XDdqn_top* inst) {
  return XDdqn_top_ReadReg(inst, xddqn_status_out);
}
inline uint32_t XDdqn_top_Get_status_out_vld(const XDdqn_top* inst) {
  return XDdqn_top_ReadReg(inst, xddqn_status_out_ctrl) & xddqn_ap_vld;
}
// Copies `length` words of q_out from word `offset`; returns the count copied (0 when out of range).
inline uint32_t XDdqn_top_Read_q_out_Words(const XDdqn_top* inst, uint32_t offset, uint32_t* data,
                                           uint32_t length) {
  if (offset + length > xddqn_q_out_words) return 0;
  for (uint32_t i = 0; i < length; ++i)
    data[i] = XDdqn_top_ReadReg(inst, xddqn_q_out_base + 4 * (offset + i));
  return length;
}

inline void XDdqn_top_InterruptGlobalEnable(const XDdqn_top* inst) {
  XDdqn_top_WriteReg(inst, xddqn_gie, 1);
}
inline void XDdqn_top_InterruptGlobalDisable(const XDdqn_top* inst) {
  XDdqn_top_WriteReg(inst, xddqn_gie, 0);
}
inline void XDdqn_top_InterruptEnable(const XDdqn_top* inst, uint32_t mask) {
  XDdqn_top_WriteReg(inst, xddqn_ier, XDdqn_top_ReadReg(inst, xddqn_ier) | mask);
}
inline void XDdqn_top_InterruptDisable(const XDdqn_top* inst, uint32_t mask) {
  XDdqn_top_WriteReg(inst, xddqn_ier, XDdqn_top_ReadReg(inst, xddqn_ier) & ~mask);
}
inline void XDdqn_top_InterruptClear(const XDdqn_top* inst, uint32_t mask) {
  XDdqn_top_WriteReg(inst, xddqn_isr, mask);  // toggle on write: a 1 clears a set bit
}
inline uint32_t XDdqn_top_InterruptGetStatus(const XDdqn_top* inst) {
  return XDdqn_top_ReadReg(inst, xddqn_isr);
}

}  // namespace cpsdrive::fw
