#pragma once
// Appends neighbour rows to a std::vector<uint32_t> through a small staging buffer that stays in
// L1, and moves whole 64-byte lines out with non-temporal stores (private to solver/src). The
// lists are hundreds of megabytes at a million particles and are written once: fetching each
// line into the cache before overwriting it would double the memory traffic.

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <vector>

#if defined(__AVX512F__) || defined(__AVX2__)
#include <immintrin.h>
#endif

namespace shockbench::solver::detail {

class RowWriter {
 public:
  // Appends to dst from index 0, growing it as needed (dst's storage and stage's are reused,
  // never shrunk). After finish(), dst holds at least 16 entries past size().
  RowWriter(std::vector<std::uint32_t>& dst, std::vector<std::uint32_t>& stage)
      : dst_(&dst), stage_(stage) {}
  // Writes to raw memory from `to`, which must have room for every entry appended.
  RowWriter(std::uint32_t* to, std::vector<std::uint32_t>& stage) : raw_(to), stage_(stage) {}

  // Entries appended so far.
  std::size_t size() const { return flushed_ + staged_; }

  // Where the next row goes: room for `count` entries plus 16 entries of vector-store overrun.
  std::uint32_t* reserve(std::size_t count) {
    if (staged_ + count + 16 > stage_.size()) {
      flush();
      if (staged_ + count + 16 > stage_.size()) stage_.resize(staged_ + count + 16 + kFlushAt);
    }
    return stage_.data() + staged_;
  }

  // The entries before `end` (a pointer from reserve, advanced) are final.
  void commit(const std::uint32_t* end) {
    staged_ = static_cast<std::size_t>(end - stage_.data());
    if (staged_ >= kFlushAt) flush();
  }

  // Moves everything into dst; a growing dst then holds at least 16 entries past size().
  void finish() {
    grow(flushed_ + staged_ + 16);
    if (staged_ > 0) std::memcpy(data() + flushed_, stage_.data(), staged_ * sizeof(std::uint32_t));
    flushed_ += staged_;
    staged_ = 0;
#if defined(__AVX512F__) || defined(__AVX2__)
    _mm_sfence();  // order the streaming stores before whatever reads the lists next
#endif
  }

 private:
  static constexpr std::size_t kFlushAt = 2048;  // entries (8 KiB)
  static constexpr std::size_t kGrowStep = 4096;

  std::uint32_t* data() {
    return dst_ != nullptr ? dst_->data() : raw_;
  }

  // dst.size() >= n. Within the capacity in small steps (resize zero-fills what it adds),
  // geometrically beyond it.
  void grow(std::size_t n) {
    if (dst_ == nullptr || dst_->size() >= n) return;
    if (dst_->capacity() >= n) {
      dst_->resize(std::min(dst_->capacity(), n + kGrowStep));
    } else {
      dst_->resize(std::max(n + kGrowStep, dst_->capacity() + dst_->capacity() / 2));
    }
  }

  // Moves the staged entries up to the last whole 64-byte line of dst, keeping the rest.
  void flush() {
    if (staged_ == 0) return;
    grow(flushed_ + staged_);
    std::uint32_t* const to = data() + flushed_;
    const std::uint32_t* const from = stage_.data();
    // Entries before the next 64-byte boundary of the destination go the ordinary way.
    const std::size_t lead =
        std::min(staged_, ((64 - (reinterpret_cast<std::uintptr_t>(to) & 63)) & 63) / 4);
    if (lead > 0) std::memcpy(to, from, lead * sizeof(std::uint32_t));
    std::size_t lines = (staged_ - lead) / 16 * 16;
#if defined(__AVX512F__)
    for (std::size_t t = lead; t < lead + lines; t += 16) {
      _mm512_stream_si512(reinterpret_cast<__m512i*>(to + t),
                          _mm512_loadu_si512(static_cast<const void*>(from + t)));
    }
#elif defined(__AVX2__)
    for (std::size_t t = lead; t < lead + lines; t += 8) {
      _mm256_stream_si256(reinterpret_cast<__m256i*>(to + t),
                          _mm256_loadu_si256(reinterpret_cast<const __m256i*>(from + t)));
    }
#else
    std::memcpy(to + lead, from + lead, lines * sizeof(std::uint32_t));
#endif
    const std::size_t moved = lead + lines;
    if (staged_ > moved) {
      std::memmove(stage_.data(), stage_.data() + moved, (staged_ - moved) * sizeof(std::uint32_t));
    }
    flushed_ += moved;
    staged_ -= moved;
  }

  std::vector<std::uint32_t>* dst_ = nullptr;
  std::uint32_t* raw_ = nullptr;
  std::vector<std::uint32_t>& stage_;
  std::size_t flushed_ = 0;
  std::size_t staged_ = 0;
};

}  // namespace shockbench::solver::detail
