#include "Tools/BenchDecode.hpp"

#include "Codec/CodecNames.hpp"
#include "Codec/Encoder.hpp"
#include "Codec/ViewDecoder.hpp"
#include "Codec/YuvConversion.hpp"
#include "Core/Error.hpp"
#include "Core/Metrics.hpp"
#include "Render/Evaluation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <limits>
#include <numeric>
#include <span>

namespace lf::tools {

namespace {

using Clock = std::chrono::steady_clock;

double millisecondsSince(Clock::time_point start) {
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

size_t streamBytes(const codec::EncodedStream& stream) {
    size_t bytes = stream.description.codecPrivate.size();
    for (const auto& packet : stream.packets) {
        bytes += packet.bytes.size();
    }
    return bytes;
}

// A fixed 64-bit LCG (Knuth's MMIX constants): the same views on every platform and standard library.
uint32_t nextRandom(uint64_t& state) {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return uint32_t(state >> 33);
}

struct Decoded {
    std::vector<ImageRGBA8> views; // every view, decoded, as RGBA8
    size_t viewYuvBytes = 0;
};

class StreamDecoder {
public:
    StreamDecoder(const codec::EncodedStream& stream, bool hardware) : stream_(stream) {
        for (const auto& packet : stream.packets) {
            infos_.push_back(packet.info);
        }
        options_.hardware = hardware;
    }
    std::unique_ptr<codec::ViewDecoder> open() const {
        return std::make_unique<codec::ViewDecoder>(
            stream_.description, infos_, [this](uint32_t index) { return stream_.packets.at(index).bytes; },
            options_);
    }

private:
    const codec::EncodedStream& stream_;
    std::vector<codec::PacketInfo> infos_;
    codec::DecoderOptions options_;
};

Decoded decodeAll(const StreamDecoder& source, const codec::StreamDescription& description,
                  size_t viewCount) {
    Decoded decoded;
    const auto decoder = source.open();
    for (uint32_t view = 0; view < viewCount; ++view) {
        const codec::YuvFrame frame = decoder->decode(view);
        decoded.viewYuvBytes = frame.byteSize();
        decoded.views.push_back(codec::yuvToRgb(frame, description.matrix, description.range));
    }
    return decoded;
}

// The light field whose stride-k inputs are the decoded views and whose other views (the targets the
// protocol compares with) are the originals.
LightField withDecodedInputs(const LightField& original, const std::vector<ImageRGBA8>& decoded, int stride) {
    LightField hybrid = original;
    for (int row = 0; row < original.grid.rows; row += stride) {
        for (int column = 0; column < original.grid.columns; column += stride) {
            const size_t index = size_t(row) * size_t(original.grid.columns) + size_t(column);
            hybrid.views[index] = decoded[index];
        }
    }
    return hybrid;
}

double renderedPsnr(const LightField& lightField, int stride, RendererBackend& backend) {
    const EvaluationResult result = evaluateStride(
        lightField, stride, [&](const LightField& inputs) { return backend.create(inputs); },
        FocusSettings{});
    return result.meanPsnr;
}

// Times the random views of every scheme of one codec and CRF interleaved: view k with each scheme's
// decoder in turn, so load on the machine (CI runners, other jobs) falls on every scheme alike and the
// speed-ups of one run compare like with like.
void measureDecoding(const std::vector<std::unique_ptr<StreamDecoder>>& sources, const DecodeBenchPlan& plan,
                     uint32_t viewCount, uint32_t reference, std::span<DecodeBenchRow> rows) {
    const std::vector<uint32_t> views = randomViews(viewCount, reference, plan.randomViews, plan.seed);
    const size_t count = sources.size();
    std::vector<std::vector<double>> times(count), referenceTimes(count);
    std::vector<uint64_t> packets(count, 0);
    for (int repeat = 0; repeat < plan.repeats; ++repeat) {
        std::vector<std::unique_ptr<codec::ViewDecoder>> decoders;
        std::vector<uint64_t> before;
        for (size_t i = 0; i < count; ++i) {
            decoders.push_back(sources[i]->open());
            const auto start = Clock::now();
            decoders[i]->decode(reference);
            referenceTimes[i].push_back(millisecondsSince(start));
            before.push_back(decoders[i]->packetsDecoded());
        }
        for (const uint32_t view : views) {
            for (size_t i = 0; i < count; ++i) {
                const auto start = Clock::now();
                decoders[i]->decode(view);
                times[i].push_back(millisecondsSince(start));
            }
        }
        for (size_t i = 0; i < count; ++i) {
            packets[i] += decoders[i]->packetsDecoded() - before[i];
            rows[i].referenceBytes = decoders[i]->referenceBytes();
            rows[i].hardware = decoders[i]->usingHardware();
        }
    }
    for (size_t i = 0; i < count; ++i) {
        rows[i].referenceMs = median(referenceTimes[i]);
        rows[i].randomViewMsMedian = median(times[i]);
        rows[i].randomViewMsMean =
            std::accumulate(times[i].begin(), times[i].end(), 0.0) / double(times[i].size());
        rows[i].packetsPerRandomView = double(packets[i]) / double(times[i].size());
    }
}

std::string datasetName(const std::string& folder) {
    std::filesystem::path path(folder);
    while (!path.empty() && path.filename().empty()) {
        path = path.parent_path();
    }
    return path.filename().string();
}

} // namespace

std::vector<uint32_t> randomViews(uint32_t viewCount, uint32_t reference, int count, uint32_t seed) {
    if (viewCount < 2) {
        fail(Errc::InvalidArgument, "random-view timing needs at least 2 views, the grid has ", viewCount);
    }
    uint64_t state = seed;
    std::vector<uint32_t> views;
    while (int(views.size()) < count) {
        const uint32_t view = nextRandom(state) % viewCount;
        if (view != reference) {
            views.push_back(view);
        }
    }
    return views;
}

DecodeBenchOutcome runDecodeBenchmark(const DecodeBenchPlan& plan,
                                      const std::function<void(const std::string&)>& log) {
    DecodeBenchOutcome outcome;
    outcome.plan = plan;
    std::unique_ptr<RendererBackend> backend;
    if (plan.stride > 0) {
        backend = std::make_unique<RendererBackend>(plan.backend.backend, plan.backend.device);
        outcome.device = backend->deviceName();
    }
    for (const std::string& folder : plan.datasets) {
        const LightField original = loadLightField(folder, plan.load);
        const GridMetadata& grid = original.grid;
        if (plan.stride > 0) {
            strideTargets(grid, plan.stride); // a stride too large for the grid fails before encoding
        }
        DecodeBenchDataset dataset;
        dataset.name = datasetName(folder);
        dataset.columns = grid.columns;
        dataset.rows = grid.rows;
        dataset.width = grid.width;
        dataset.height = grid.height;
        dataset.viewRgbaBytes = size_t(grid.width) * size_t(grid.height) * 4;
        dataset.allViewsRgbaBytes = dataset.viewRgbaBytes * original.views.size();
        dataset.originalRenderedPsnr = std::numeric_limits<double>::quiet_NaN();
        if (backend) {
            dataset.originalRenderedPsnr = renderedPsnr(original, plan.stride, *backend);
        }
        outcome.datasets.push_back(dataset);
        const uint32_t viewCount = uint32_t(original.views.size());

        for (const codec::VideoCodec videoCodec : plan.codecs) {
            for (const int crf : videoCodec == codec::VideoCodec::Hevc ? plan.hevcCrfs : plan.vp9Crfs) {
                // Encode every scheme, time them together, then measure each one's quality.
                std::vector<codec::EncodedStream> streams;
                std::vector<std::unique_ptr<StreamDecoder>> sources;
                std::vector<DecodeBenchRow> rows;
                for (const SchemeChoice& scheme : plan.schemes) {
                    DecodeBenchRow row;
                    row.dataset = dataset.name;
                    row.codec = videoCodec;
                    row.scheme = scheme;
                    row.crf = crf;
                    codec::EncodeSettings settings;
                    settings.codec = videoCodec;
                    settings.scheme = scheme.scheme;
                    settings.gopLength = scheme.gopLength;
                    settings.crf = crf;
                    settings.chroma = plan.chroma;
                    settings.bitDepth = plan.bitDepth;
                    const auto start = Clock::now();
                    streams.push_back(codec::encodeViews(original.views, grid.columns, grid.rows, settings));
                    row.encodeSeconds = millisecondsSince(start) / 1000.0;
                    row.sizeBytes = streamBytes(streams.back());
                    rows.push_back(row);
                }
                for (const codec::EncodedStream& stream : streams) {
                    sources.push_back(std::make_unique<StreamDecoder>(stream, plan.hardware));
                }
                measureDecoding(sources, plan, viewCount,
                                codec::defaultReferenceView(grid.columns, grid.rows), rows);

                for (size_t i = 0; i < rows.size(); ++i) {
                    DecodeBenchRow& row = rows[i];
                    const Decoded decoded = decodeAll(*sources[i], streams[i].description, viewCount);
                    row.viewYuvBytes = decoded.viewYuvBytes;
                    std::vector<double> psnrs;
                    for (size_t v = 0; v < decoded.views.size(); ++v) {
                        psnrs.push_back(psnr(toFloat(decoded.views[v]), toFloat(original.views[v])));
                    }
                    row.decodedPsnr = std::accumulate(psnrs.begin(), psnrs.end(), 0.0) / double(psnrs.size());
                    row.decodedPsnrMin = *std::min_element(psnrs.begin(), psnrs.end());
                    row.renderedPsnr = std::numeric_limits<double>::quiet_NaN();
                    if (backend) {
                        row.renderedPsnr = renderedPsnr(
                            withDecodedInputs(original, decoded.views, plan.stride), plan.stride, *backend);
                    }
                    char line[256];
                    std::snprintf(line, sizeof(line),
                                  "%s %s crf %d %s: %.1f kB, encode %.1f s, random view %.3f ms, "
                                  "decoded %.2f dB",
                                  dataset.name.c_str(), codec::codecName(videoCodec), crf,
                                  codec::schemeLabel(row.scheme.scheme, row.scheme.gopLength).c_str(),
                                  double(row.sizeBytes) / 1000.0, row.encodeSeconds, row.randomViewMsMedian,
                                  row.decodedPsnr);
                    log(line);
                    outcome.rows.push_back(row);
                }
            }
        }
    }
    return outcome;
}

} // namespace lf::tools
