// SPDX-License-Identifier: GPL-3.0-or-later
// The digest's hasher: a 64-bit fingerprint of the flight's state, fed field by field through
// the field lists of flight_state.h (Simulation::digest, in digest.cpp, says what goes in).
#pragma once

#include "engine/flight/flight_state.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <type_traits>
#include <vector>

namespace ofs {

namespace detail {

template <typename T>
struct IsOptional : std::false_type {};
template <typename T>
struct IsOptional<std::optional<T>> : std::true_type {};
template <typename T>
struct IsLateField : std::false_type {};
template <typename T>
struct IsLateField<LateField<T>> : std::true_type {};
template <typename T>
struct IsVector : std::false_type {};
template <typename T>
struct IsVector<std::vector<T>> : std::true_type {};
template <typename T>
struct IsArray : std::false_type {};
template <typename T, std::size_t N>
struct IsArray<std::array<T, N>> : std::true_type {};

} // namespace detail

// A 64-bit digest over the fields fed to it, field by field (never a struct's padding).
// FNV-1a's offset and prime with a final avalanche: not cryptographic, only a fingerprint.
class Digest {
public:
    void bytes(const void* data, std::size_t size) {
        const auto* p = static_cast<const unsigned char*>(data);
        for (std::size_t i = 0; i < size; ++i)
            hash_ = (hash_ ^ p[i]) * 0x100000001b3ULL;
    }
    // Memory goes by 8-byte words: 64 KiB per digest must stay cheap.
    void words(std::span<const std::uint8_t> data) {
        std::size_t i = 0;
        for (; i + 8 <= data.size(); i += 8) {
            std::uint64_t word;
            std::memcpy(&word, data.data() + i, 8);
            hash_ = (hash_ ^ word) * 0x100000001b3ULL;
            hash_ ^= hash_ >> 32;
        }
        bytes(data.data() + i, data.size() - i);
    }
    // Any field of the flight's state: numbers and enums by their bytes, a string by its length
    // and bytes, vectors and quaternions
    // by their components, optionals by whether they hold a value and then the value, arrays
    // element by element, and structs through their field lists (engine/flight/flight_state.h).
    template <typename T>
    void add(const T& value) {
        if constexpr (HasFields<T>) {
            visitFields(value, [this](const auto& field) { add(field); });
        } else if constexpr (detail::IsLateField<T>::value) {
            if (value) add(static_cast<const std::optional<typename T::value_type>&>(value));
        } else if constexpr (detail::IsOptional<T>::value) {
            add(value.has_value());
            if (value) add(*value);
        } else if constexpr (detail::IsArray<T>::value) {
            for (const auto& element : value)
                add(element);
        } else if constexpr (std::is_same_v<T, std::string>) {
            add(value.size());
            bytes(value.data(), value.size());
        } else if constexpr (detail::IsVector<T>::value) {
            add(value.size());
            for (const auto& element : value)
                add(element);
        } else {
            static_assert(std::is_arithmetic_v<T> || std::is_enum_v<T>,
                          "a state field the digest cannot read: give its type a field list");
            bytes(&value, sizeof value);
        }
    }
    void add(const glm::dvec3& v) {
        add(v.x);
        add(v.y);
        add(v.z);
    }
    // A flight's sky by its setup: the same sky whatever span it was integrated over.
    void add(const std::shared_ptr<const sky::FlightSky>& sky) {
        add(sky ? sky->setupDigest() : std::uint64_t{0});
    }
    void add(const glm::dquat& q) {
        add(q.w);
        add(q.x);
        add(q.y);
        add(q.z);
    }
    [[nodiscard]] std::uint64_t value() const {
        std::uint64_t h = hash_;
        h ^= h >> 33;
        h *= 0xff51afd7ed558ccdULL;
        h ^= h >> 33;
        return h;
    }

private:
    std::uint64_t hash_ = 0xcbf29ce484222325ULL;
};

} // namespace ofs
