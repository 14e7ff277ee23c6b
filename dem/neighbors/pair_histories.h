#pragma once
// The pair list's contact histories (dem/contact/contact_history.h), one array per slot, holding only the slots
// the contact law's parts keep (PartDescriptor::history): the Mindlin spring's stretch always, the EPSD rolling
// torque and the normal part's own value (EEPA's plastic overlap) only where such a part is in use. A settled
// bed under Hertz-Mindlin with CDT rolling then carries 24 bytes a pair for its history instead of the 56 of a
// whole record (docs/architecture.md, "Memory"). The force loop reads and writes the stretch in place; the
// scalar path and the files read and write whole records (get, set), a slot not kept reading as zero.
#include <cstddef>
#include <vector>

#include "dem/contact/contact_history.h"
#include "dem/types.h"

namespace rollsim::dem {

class PairHistories {
 public:
  // Which of the optional slots are kept (both, until a Simulation sets them from its law, so that a state read
  // from a file loses nothing before then). A slot no longer kept is dropped; one newly kept starts at zero.
  void keep(bool rolling_torque, bool normal_state) {
    keep_rolling_torque_ = rolling_torque, keep_normal_state_ = normal_state;
    fit_optional();
    if (!rolling_torque) std::vector<Vec3>().swap(rolling_torque_);
    if (!normal_state) std::vector<double>().swap(normal_state_);
  }
  bool keeps_rolling_torque() const { return keep_rolling_torque_; }
  bool keeps_normal_state() const { return keep_normal_state_; }
  // The same slots as `other` keeps (a rebuilt list after the one it replaces).
  void keep_as(const PairHistories& other) { keep(other.keep_rolling_torque_, other.keep_normal_state_); }

  std::size_t size() const { return tangential_.size(); }
  void resize(std::size_t n) {
    tangential_.resize(n, Vec3::Zero());
    fit_optional();
  }
  void push_back(const ContactHistory& h) {
    tangential_.push_back(h.tangential_displacement);
    if (keep_rolling_torque_) rolling_torque_.push_back(h.rolling_torque);
    if (keep_normal_state_) normal_state_.push_back(h.normal_state);
  }

  Vec3& tangential(std::size_t k) { return tangential_[k]; }
  const Vec3& tangential(std::size_t k) const { return tangential_[k]; }

  ContactHistory get(std::size_t k) const {
    ContactHistory h;
    h.tangential_displacement = tangential_[k];
    if (keep_rolling_torque_) h.rolling_torque = rolling_torque_[k];
    if (keep_normal_state_) h.normal_state = normal_state_[k];
    return h;
  }
  // A slot not kept is not stored: the law in use never writes it.
  void set(std::size_t k, const ContactHistory& h) {
    tangential_[k] = h.tangential_displacement;
    if (keep_rolling_torque_) rolling_torque_[k] = h.rolling_torque;
    if (keep_normal_state_) normal_state_[k] = h.normal_state;
  }
  void clear_at(std::size_t k) { set(k, ContactHistory{}); }

  // Whole records, for files (the layout of a checkpoint does not depend on which slots a law keeps).
  std::vector<ContactHistory> records() const {
    std::vector<ContactHistory> out(size());
    for (std::size_t k = 0; k < out.size(); ++k) out[k] = get(k);
    return out;
  }
  void assign(const std::vector<ContactHistory>& records) {
    resize(records.size());
    for (std::size_t k = 0; k < records.size(); ++k) set(k, records[k]);
  }

  std::size_t capacity_bytes() const {
    return tangential_.capacity() * sizeof(Vec3) + rolling_torque_.capacity() * sizeof(Vec3) +
           normal_state_.capacity() * sizeof(double);
  }

 private:
  void fit_optional() {
    if (keep_rolling_torque_) rolling_torque_.resize(tangential_.size(), Vec3::Zero());
    if (keep_normal_state_) normal_state_.resize(tangential_.size(), 0.0);
  }

  std::vector<Vec3> tangential_;      // m, the Mindlin spring's stretch of i relative to j
  std::vector<Vec3> rolling_torque_;  // N m, EPSD's rolling spring torque on i; empty unless kept
  std::vector<double> normal_state_;  // the normal part's own value; empty unless kept
  bool keep_rolling_torque_ = true, keep_normal_state_ = true;
};

}  // namespace rollsim::dem
