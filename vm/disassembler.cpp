// SPDX-License-Identifier: GPL-3.0-or-later
// The disassembler: byte-code back to text that `assemble` turns into exactly the same bytes.
//
// Code is found by following it from address 0: fall-through, and the targets of jz..jmp (jmpr's
// target is not known, so what only jmpr reaches reads as data). Where two paths decode overlapping
// instructions the lower address wins and the other jump keeps its numeric target. Everything else
// is data, written so that it round-trips for ANY image of at most 64,512 bytes (what fits below
// the telemetry block):
//   - a run of at least 3 printable characters ending in a zero byte becomes `db "text"`
//     (db appends that zero);
//   - all other bytes become `byte 0x.., ...` lines: our one extension, since every other data
//     directive emits 4, 8 or zero-terminated bytes and so cannot end an image on an arbitrary
//     byte.
// An instruction whose text would not read back to the same bits (a NaN with a payload) is data.
#include "vm/disassembler.h"
#include "vm/program.h"

#include "vm/assembler_text.h"
#include "vm/isa.h"
#include "vm/memory_map.h"
#include "vm/operand_decoder.h"

#include <cstdio>
#include <cstring>
#include <map>
#include <optional>

namespace ofs::vm {

namespace {

// The interpreter's own decoder, so a byte the VM would refuse is data here; nullopt when the
// bytes there are no valid instruction.
std::optional<DecodedInstruction> decode(const std::uint8_t* bytes, std::size_t available) {
    const DecodedInstruction d = decodeInstruction(bytes, available);
    if (!d.ok()) return std::nullopt;
    return d;
}

bool isJump(const InstructionInfo& info) {
    return info.operandCount == 1 && info.operands[0] == OperandKind::Address;
}

std::string hexAddress(std::uint32_t address) {
    char buffer[16];
    std::snprintf(buffer, sizeof buffer, address <= 0xFFFF ? "0x%04X" : "0x%X", address);
    return buffer;
}

std::string labelName(std::uint32_t address) {
    char buffer[16];
    std::snprintf(buffer, sizeof buffer, "L_%04X", address);
    return buffer;
}

// `labels` (address -> name) and telemetry names are used by disassemble(); disassembleOne
// prints plain numbers.
std::string format(const DecodedInstruction& d,
                   const std::map<std::uint32_t, std::string>* labels) {
    std::string out(d.info->mnemonic);
    for (int i = 0; i < d.info->operandCount; ++i) {
        out += i ? ", " : " ";
        switch (d.info->operands[static_cast<std::size_t>(i)]) {
        case OperandKind::IntReg:
            out += "r" + std::to_string(d.registers[static_cast<std::size_t>(i)]);
            break;
        case OperandKind::FloatReg:
            out += "f" + std::to_string(d.registers[static_cast<std::size_t>(i)]);
            break;
        case OperandKind::Imm32: {
            const PredefinedName* slot = labels ? telemetryAt(d.word) : nullptr;
            if (slot && slot->value == d.word)
                out += slot->name;
            else
                out += std::to_string(static_cast<std::int32_t>(d.word));
            break;
        }
        case OperandKind::Address: {
            const auto it = labels ? labels->find(d.word)
                                   : std::map<std::uint32_t, std::string>::const_iterator{};
            out += labels && it != labels->end() ? it->second : hexAddress(d.word);
            break;
        }
        case OperandKind::Float64:
            out += text::formatDouble(d.value);
            break;
        }
    }
    return out;
}

// Decodes and checks that the printed form reads back to the same bits.
std::optional<DecodedInstruction> decodeExact(const std::vector<std::uint8_t>& image,
                                              std::size_t address) {
    auto d = decode(image.data() + address, image.size() - address);
    if (!d) return std::nullopt;
    for (int i = 0; i < d->info->operandCount; ++i) {
        if (d->info->operands[static_cast<std::size_t>(i)] != OperandKind::Float64) continue;
        const text::FloatResult back = text::parseFloat(text::formatDouble(d->value));
        if (back.status != text::NumberStatus::Ok ||
            std::memcmp(&back.value, &d->value, sizeof(double)) != 0)
            return std::nullopt;
    }
    return d;
}

bool isTextByte(std::uint8_t c) {
    return (c >= 0x20 && c < 0x7F) || c == '\n' || c == '\t' || c == '\r';
}

class DataWriter {
public:
    explicit DataWriter(std::string& out) : out_(out) {}

    void write(const std::vector<std::uint8_t>& image, std::size_t begin, std::size_t end) {
        std::size_t i = begin;
        while (i < end) {
            std::size_t j = i;
            while (j < end && isTextByte(image[j]))
                ++j;
            if (j < end && image[j] == 0 && j - i >= 3) {
                flush();
                const std::string bytes(image.begin() + static_cast<std::ptrdiff_t>(i),
                                        image.begin() + static_cast<std::ptrdiff_t>(j));
                out_ += "        db \"" + text::escapeString(bytes) + "\"\n";
                i = j + 1;
                continue;
            }
            // No string starts anywhere in [i, j): every suffix of the run meets the same end.
            for (std::size_t k = i; k < std::max(j, i + 1); ++k)
                add(image[k]);
            i = std::max(j, i + 1);
        }
        flush();
    }

private:
    void add(std::uint8_t byte) {
        pending_.push_back(byte);
        if (pending_.size() == 8) flush();
    }
    void flush() {
        if (pending_.empty()) return;
        out_ += "        byte ";
        char buffer[8];
        for (std::size_t k = 0; k < pending_.size(); ++k) {
            std::snprintf(buffer, sizeof buffer, k ? ", 0x%02X" : "0x%02X", pending_[k]);
            out_ += buffer;
        }
        out_ += '\n';
        pending_.clear();
    }

    std::string& out_;
    std::vector<std::uint8_t> pending_;
};

} // namespace

DisassembledInstruction disassembleOne(const std::uint8_t* bytes, std::size_t available) {
    const auto d = decode(bytes, available);
    if (!d) {
        if (available == 0) return {};
        char buffer[16];
        std::snprintf(buffer, sizeof buffer, "byte 0x%02X", bytes[0]);
        return {buffer, 0};
    }
    return {format(*d, nullptr), d->size};
}

std::string disassemble(const std::vector<std::uint8_t>& image) {
    const std::size_t n = image.size();
    std::string out = "; disassembled by ofs: " + std::to_string(n) + " bytes\n";

    // Find code: every address reached from 0 by fall-through or a jump.
    std::vector<char> isStart(n, 0), visited(n, 0);
    std::vector<std::size_t> work;
    if (n) work.push_back(0);
    while (!work.empty()) {
        const std::size_t p = work.back();
        work.pop_back();
        if (p >= n || visited[p]) continue;
        visited[p] = 1;
        const auto d = decodeExact(image, p);
        if (!d) continue;
        isStart[p] = 1;
        if (isJump(*d->info) && d->word < n) work.push_back(d->word);
        const Opcode op = d->info->opcode;
        if (op != Opcode::Halt && op != Opcode::Jmp && op != Opcode::Jmpr && op != Opcode::Ret)
            work.push_back(p + static_cast<std::size_t>(d->size));
    }

    // Lay it out in address order; a start inside an earlier instruction is not one.
    struct Item {
        std::size_t address;
        std::size_t size;
        std::optional<DecodedInstruction> code;
    };
    std::vector<Item> items;
    std::vector<char> codeStart(n + 1, 0), inData(n + 1, 0);
    for (std::size_t p = 0; p < n;) {
        if (isStart[p]) {
            auto d = decodeExact(image, p);
            items.push_back({p, static_cast<std::size_t>(d->size), d});
            codeStart[p] = 1;
            p += static_cast<std::size_t>(d->size);
        } else {
            if (items.empty() || items.back().code) items.push_back({p, 0, std::nullopt});
            ++items.back().size;
            inData[p] = 1;
            ++p;
        }
    }

    // Labels for jump targets that begin an instruction, fall in data, or are the image's end.
    std::map<std::uint32_t, std::string> labels;
    for (const Item& item : items)
        if (item.code && isJump(*item.code->info) && item.code->word <= n &&
            (item.code->word == n || codeStart[item.code->word] || inData[item.code->word]))
            labels.emplace(item.code->word, labelName(item.code->word));

    DataWriter data(out);
    for (const Item& item : items) {
        if (item.code) {
            if (labels.count(static_cast<std::uint32_t>(item.address)))
                out += labelName(static_cast<std::uint32_t>(item.address)) + ":\n";
            std::string line = "        " + format(*item.code, &labels);
            line.resize(std::max<std::size_t>(line.size() + 1, 40), ' ');
            char comment[16];
            std::snprintf(comment, sizeof comment, "; %04zX", item.address);
            out += line + comment + "\n";
            continue;
        }
        // Split data at labelled addresses so each label lands on its byte.
        std::size_t begin = item.address;
        const std::size_t end = item.address + item.size;
        auto it = labels.lower_bound(static_cast<std::uint32_t>(begin));
        while (begin < end) {
            std::size_t stop = end;
            if (it != labels.end() && it->first < end) stop = it->first;
            data.write(image, begin, stop);
            if (stop < end) {
                out += it->second + ":\n";
                ++it;
            }
            begin = stop;
        }
    }
    if (labels.count(static_cast<std::uint32_t>(n)))
        out += labelName(static_cast<std::uint32_t>(n)) + ":\n";
    return out;
}

} // namespace ofs::vm
