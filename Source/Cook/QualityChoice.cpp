#include "Cook/QualityChoice.hpp"

#include "Codec/CodecNames.hpp"
#include "Codec/Encoder.hpp"
#include "Core/Error.hpp"

#include <charconv>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

namespace lf::cook {

namespace {

constexpr std::string_view kHeader = "lightfield-quality-choice 1";
constexpr std::uintmax_t kMaxRecordBytes = 1 << 20; // a record is a few kB: dozens of sample lines

// Text that reads back as the same double (15 significant digits where they do, else 17), so a choice read
// back gives the cooker parameters of the cook that made it.
std::string exact(double value) {
    char text[40];
    std::snprintf(text, sizeof text, "%.15g", value);
    double back = 0.0;
    std::from_chars(text, text + std::strlen(text), back);
    if (back != value && !std::isnan(value)) {
        std::snprintf(text, sizeof text, "%.17g", value);
    }
    return text;
}

// Reads "name=value" pairs of one line, in the order written.
class Fields {
public:
    Fields(std::string_view text, const std::string& where) : where_(where) {
        std::size_t start = 0;
        while (start < text.size()) {
            std::size_t end = text.find(' ', start);
            if (end == std::string_view::npos) {
                end = text.size();
            }
            fields_.push_back(text.substr(start, end - start));
            start = end + 1;
        }
    }
    std::string_view next(std::string_view name) {
        if (index_ >= fields_.size()) {
            fail(Errc::BadAsset, where_, ": '", name, "=' is missing");
        }
        const std::string_view field = fields_[index_++];
        if (field.substr(0, name.size()) != name || field.size() <= name.size() ||
            field[name.size()] != '=') {
            fail(Errc::BadAsset, where_, ": expected '", name, "=...', found '", field, "'");
        }
        return field.substr(name.size() + 1);
    }
    template <typename T>
    T number(std::string_view name) {
        const std::string_view text = next(name);
        T value{};
        const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
        if (error != std::errc() || end != text.data() + text.size()) {
            fail(Errc::BadAsset, where_, ": ", name, "='", text, "' is not a number");
        }
        return value;
    }
    void end() const {
        if (index_ != fields_.size()) {
            fail(Errc::BadAsset, where_, ": unexpected '", fields_[index_], "'");
        }
    }

private:
    std::string where_;
    std::vector<std::string_view> fields_;
    std::size_t index_ = 0;
};

// "C,R HASH": the grid position (for people to read) and the view's hash.
SampleViewHash parseSample(std::string_view value, const std::string& where) {
    const std::size_t comma = value.find(',');
    const std::size_t space = value.find(' ');
    SampleViewHash sample;
    const auto read = [&](std::string_view text, auto& target, int base) {
        const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), target, base);
        return error == std::errc() && end == text.data() + text.size() && !text.empty();
    };
    if (comma == std::string_view::npos || space == std::string_view::npos || comma > space ||
        !read(value.substr(0, comma), sample.column, 10) ||
        !read(value.substr(comma + 1, space - comma - 1), sample.row, 10) || value.size() - space - 1 != 16 ||
        !read(value.substr(space + 1), sample.hash, 16)) {
        fail(Errc::BadAsset, where, ": expected 'sample C,R HASH' (16 hex digits), found 'sample ", value,
             "'");
    }
    return sample;
}

bool yesNo(std::string_view text, const std::string& where) {
    if (text != "yes" && text != "no") {
        fail(Errc::BadAsset, where, ": met='", text, "' is not yes or no");
    }
    return text == "yes";
}

} // namespace

std::string qualityRequestText(const CookSettings& s) {
    const codec::EncodeSettings& e = s.encode;
    const std::string quality =
        s.maxLossDb
            ? concat("quality=auto max-loss=", exact(*s.maxLossDb),
                     " bit-depth=", s.chooseBitDepth ? std::string("chosen") : std::to_string(e.bitDepth))
            : concat("quality=fixed crf=", codec::resolvedCrf(e), " bit-depth=", e.bitDepth);
    return concat(quality, " codec=", codec::codecName(e.codec),
                  " scheme=", codec::schemeLabel(e.scheme, e.gopLength),
                  " chroma=", codec::chromaName(e.chroma), " matrix=", codec::matrixName(e.matrix),
                  " range=", codec::rangeName(e.range));
}

std::string qualityGridText(const GridMetadata& grid, std::uint32_t reference) {
    const std::string focus = grid.focusRange
                                  ? concat(exact(grid.focusRange->min), ",", exact(grid.focusRange->max))
                                  : std::string("auto");
    return concat(grid.columns, "x", grid.rows, " view=", grid.width, "x", grid.height,
                  " spacing=", exact(grid.spacingX), ",", exact(grid.spacingY), " fov=", exact(grid.fovX),
                  " d0=", exact(grid.d0), " focus=", focus,
                  " reference=", reference % std::uint32_t(grid.columns), ",",
                  reference / std::uint32_t(grid.columns));
}

std::string formatQualityRecord(const QualityRecord& r) {
    std::string text =
        concat(kHeader, "\ncooker ", r.cooker, "\nrequest ", r.request, "\ngrid ", r.grid, "\n");
    for (const SampleViewHash& sample : r.sample) {
        char hash[17];
        std::snprintf(hash, sizeof hash, "%016" PRIx64, sample.hash);
        text += concat("sample ", sample.column, ",", sample.row, " ", hash, "\n");
    }
    if (r.chosen) {
        text += concat("chosen crf=", r.chosen->crf, " bit-depth=", r.chosen->bitDepth,
                       " loss=", exact(r.chosen->lossDb), " met=", r.chosen->met ? "yes" : "no", "\n");
    }
    for (const QualityCandidate& c : r.tried) {
        text += concat("candidate crf=", c.crf, " bit-depth=", c.bitDepth, " sample-bytes=", c.sampleBytes,
                       " loss=", exact(c.lossDb), " decoded-psnr=", exact(c.decodedPsnr), "\n");
    }
    return text;
}

QualityRecord parseQualityRecord(std::string_view text, const std::string& source) {
    QualityRecord record;
    record.source = source;
    const std::string name = concat("quality choice file '", source, "'");
    std::vector<std::string_view> lines;
    for (std::size_t start = 0; start < text.size();) {
        std::size_t end = text.find('\n', start);
        if (end == std::string_view::npos) {
            fail(Errc::BadAsset, name, " is truncated (its last line has no end)");
        }
        lines.push_back(text.substr(start, end - start));
        start = end + 1;
    }
    if (lines.empty() || lines.front() != kHeader) {
        fail(Errc::BadAsset, name, " is not a quality choice (its first line is not '", kHeader,
             "'; write one with lightfield cook IN FILE --choose-quality)");
    }
    // The fixed lines, in order, then the repeated ones.
    const char* const required[] = {"cooker", "request", "grid"};
    std::string* const targets[] = {&record.cooker, &record.request, &record.grid};
    std::size_t line = 1;
    const auto where = [&](std::size_t at) {
        return concat(name, " line ", at + 1);
    };
    const auto split = [&](std::size_t at, std::string_view& key, std::string_view& value) {
        const std::size_t space = lines[at].find(' ');
        if (space == std::string_view::npos || space + 1 == lines[at].size()) {
            fail(Errc::BadAsset, where(at), ": expected 'KEY VALUE', found '", lines[at], "'");
        }
        key = lines[at].substr(0, space);
        value = lines[at].substr(space + 1);
    };
    for (int i = 0; i < 3; ++i, ++line) {
        std::string_view key, value;
        if (line >= lines.size()) {
            fail(Errc::BadAsset, name, " has no '", required[i], "' line");
        }
        split(line, key, value);
        if (key != required[i]) {
            fail(Errc::BadAsset, where(line), ": expected '", required[i], " ...', found '", lines[line],
                 "'");
        }
        *targets[i] = std::string(value);
    }
    for (; line < lines.size(); ++line) {
        std::string_view key, value;
        split(line, key, value);
        if (key == "sample" && !record.chosen && record.tried.empty()) {
            record.sample.push_back(parseSample(value, where(line)));
        } else if (key == "chosen" && !record.chosen && record.tried.empty()) {
            Fields fields(value, where(line));
            ChosenQuality chosen;
            chosen.crf = fields.number<int>("crf");
            chosen.bitDepth = fields.number<int>("bit-depth");
            chosen.lossDb = fields.number<double>("loss");
            chosen.met = yesNo(fields.next("met"), where(line));
            fields.end();
            if (chosen.crf < 1 || chosen.crf > 63 || (chosen.bitDepth != 8 && chosen.bitDepth != 10)) {
                fail(Errc::BadAsset, where(line), ": CRF ", chosen.crf, " at ", chosen.bitDepth,
                     " bits is not a quality the search chooses");
            }
            record.chosen = chosen;
        } else if (key == "candidate" && record.chosen) {
            Fields fields(value, where(line));
            QualityCandidate candidate;
            candidate.crf = fields.number<int>("crf");
            candidate.bitDepth = fields.number<int>("bit-depth");
            candidate.sampleBytes = fields.number<std::uint64_t>("sample-bytes");
            candidate.lossDb = fields.number<double>("loss");
            candidate.decodedPsnr = fields.number<double>("decoded-psnr");
            fields.end();
            record.tried.push_back(candidate);
        } else {
            fail(Errc::BadAsset, where(line), ": '", key,
                 "' is not expected here (sample lines, then one chosen line, then candidate lines)");
        }
    }
    if (record.chosen.has_value() != !record.sample.empty()) {
        fail(Errc::BadAsset, name,
             record.chosen ? " has a chosen quality but no sample views"
                           : " has sample views but no chosen quality");
    }
    return record;
}

QualityRecord readQualityRecord(const std::filesystem::path& path) {
    std::error_code error;
    const std::uintmax_t size = std::filesystem::file_size(path, error);
    if (!error && size > kMaxRecordBytes) {
        fail(Errc::BadAsset, "quality choice file '", path.string(), "' is ", size,
             " bytes: not a quality choice (those are a few kilobytes)");
    }
    std::ifstream file(path, std::ios::binary);
    if (!file) {
        fail(Errc::BadAsset, "quality choice file '", path.string(),
             "' cannot be read (write it with lightfield cook IN FILE --choose-quality)");
    }
    std::ostringstream text;
    text << file.rdbuf();
    if (file.bad()) {
        fail(Errc::BadAsset, "quality choice file '", path.string(), "' cannot be read");
    }
    return parseQualityRecord(text.str(), path.string());
}

void requireQualityRecordFits(const QualityRecord& given, const QualityRecord& expected) {
    const std::string name = concat("quality choice file '", given.source, "'");
    constexpr std::string_view again =
        "; choose again (lightfield cook IN FILE --choose-quality with this cook's settings)";
    if (given.cooker != expected.cooker) {
        fail(Errc::InvalidArgument, name, " was written by ", given.cooker, ", this is ", expected.cooker,
             again);
    }
    if (given.request != expected.request) {
        fail(Errc::InvalidArgument, name, " was chosen for '", given.request, "', this cook asks for '",
             expected.request, "'", again);
    }
    if (given.grid != expected.grid) {
        fail(Errc::InvalidArgument, name, " was chosen for the grid '", given.grid, "', the input is '",
             expected.grid, "'", again);
    }
    if (given.sample.size() != expected.sample.size()) {
        fail(Errc::BadAsset, name, " lists ", given.sample.size(), " sample views, the search reads ",
             expected.sample.size());
    }
    for (std::size_t i = 0; i < given.sample.size(); ++i) {
        const SampleViewHash& a = given.sample[i];
        const SampleViewHash& b = expected.sample[i];
        if (a.column != b.column || a.row != b.row) {
            fail(Errc::BadAsset, name, " lists sample view ", a.column, ",", a.row,
                 " where the search reads ", b.column, ",", b.row);
        }
        if (a.hash != b.hash) {
            fail(Errc::InvalidArgument, name, " is stale: view ", b.column, ",", b.row,
                 " of the input differs from the one its search measured", again);
        }
    }
}

} // namespace lf::cook
