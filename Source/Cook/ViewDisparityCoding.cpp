#include "Cook/ViewDisparityCoding.hpp"

#include "Asset/Lfa/LfaSections.hpp"
#include "Codec/SingleIEncoder.hpp"
#include "Codec/ViewDecoder.hpp"
#include "Core/Error.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

namespace lf::cook {

namespace {

constexpr int kScanSteps = 32; // the node's hypotheses (cellMapSettings): what "a step" means here

int ceilDiv(int a, int b) {
    return (a + b - 1) / b;
}

// `map` (at `from`, native size / from) point-sampled at native size / `to`: map pixel (x, y) takes the
// sample that holds native position ((x + ½)·to, (y + ½)·to). No averaging: a silhouette's two sides stay two
// surfaces, never a blend that no view saw.
ImageF pointSampled(const ImageF& map, int from, int to, int width, int height) {
    ImageF out(ceilDiv(width, to), ceilDiv(height, to), 1);
    for (int y = 0; y < out.height; ++y) {
        const int sy = std::min(map.height - 1, int((double(y) + 0.5) * to / from));
        for (int x = 0; x < out.width; ++x) {
            const int sx = std::min(map.width - 1, int((double(x) + 0.5) * to / from));
            out.data[std::size_t(y) * out.width + x] = map.data[std::size_t(sy) * map.width + sx];
        }
    }
    return out;
}

// The maps at `divisor`: as given, or point-sampled down from divisor 1.
ViewDisparityMaps atDivisor(const ViewDisparityMaps& maps, const GridMetadata& grid, int divisor) {
    if (maps.divisor == divisor) {
        return maps;
    }
    if (divisor % maps.divisor != 0) {
        fail(Errc::InvalidArgument, "view disparity: maps at divisor ", maps.divisor,
             " cannot be sampled to divisor ", divisor);
    }
    ViewDisparityMaps out;
    out.divisor = divisor;
    for (const ImageF& map : maps.maps) { // a shard's maps of views it does not hold stay empty
        out.maps.push_back(
            map.data.empty() ? ImageF() : pointSampled(map, maps.divisor, divisor, grid.width, grid.height));
    }
    out.width = ceilDiv(grid.width, divisor);
    out.height = ceilDiv(grid.height, divisor);
    return out;
}

// The maps' count and size (each coded map's own size is checked as it is quantised).
void requireFits(const ViewDisparityMaps& maps, const GridMetadata& grid) {
    const int width = ceilDiv(grid.width, std::max(1, maps.divisor));
    const int height = ceilDiv(grid.height, std::max(1, maps.divisor));
    if (maps.divisor < 1 || maps.maps.size() != std::size_t(grid.viewCount()) || maps.width != width ||
        maps.height != height) {
        fail(Errc::InvalidArgument, "view disparity: ", maps.maps.size(), " maps of ", maps.width, " x ",
             maps.height, " at divisor ", maps.divisor, " do not fit the ", grid.columns, " x ", grid.rows,
             " grid of ", grid.width, " x ", grid.height, " views (", grid.viewCount(), " maps of ", width,
             " x ", height, ")");
    }
}

double percentile(std::vector<float>& values, double p) {
    if (values.empty()) {
        return 0.0;
    }
    const auto k = std::size_t(std::min(double(values.size() - 1), std::floor(p * double(values.size()))));
    std::nth_element(values.begin(), values.begin() + std::ptrdiff_t(k), values.end());
    return values[k];
}

// The 3 x 3 neighbourhood of (x, y) spans more than `step`: a depth edge.
bool atSilhouette(const ImageF& map, int x, int y, float step) {
    float lo = map.data[std::size_t(y) * map.width + x];
    float hi = lo;
    for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
            const int sx = std::clamp(x + dx, 0, map.width - 1);
            const int sy = std::clamp(y + dy, 0, map.height - 1);
            const float v = map.data[std::size_t(sy) * map.width + sx];
            lo = std::min(lo, v);
            hi = std::max(hi, v);
        }
    }
    return hi - lo > step;
}

} // namespace

codec::EncodeSettings viewDisparityEncodeSettings(int width, int height, const ViewDisparityCoding& coding) {
    codec::EncodeSettings settings;
    settings.codec = codec::VideoCodec::Vp9;
    settings.scheme = codec::Scheme::SingleI;
    settings.crf = coding.crf;
    settings.chroma =
        width % 2 == 0 && height % 2 == 0 ? codec::ChromaFormat::Yuv420 : codec::ChromaFormat::Yuv444;
    settings.bitDepth = coding.bitDepth;
    settings.matrix = codec::YuvMatrix::Bt709;
    settings.range = codec::YuvRange::Full;
    return settings;
}

FocusRange viewDisparityCodeRange(const FocusRange& scan) {
    const float margin = float(kViewDisparityMargin) * (scan.max - scan.min) / float(kScanSteps);
    return {scan.min - margin, scan.max + margin};
}

lfa::CodedMaps codeViewDisparity(const ViewDisparityMaps& given, const GridMetadata& grid,
                                 const FocusRange& scan, std::uint32_t reference,
                                 std::span<const std::uint32_t> views, const ViewDisparityCoding& coding) {
    requireFits(given, grid);
    if (coding.bitDepth != 8 && coding.bitDepth != 10 && !(coding.lossless && coding.bitDepth == 12)) {
        fail(Errc::InvalidArgument, "view disparity: bit depth ", coding.bitDepth, " is not 8 or 10",
             coding.lossless ? " or 12" : " (12 for lossless maps)");
    }
    if (!(scan.max > scan.min)) {
        fail(Errc::InvalidArgument, "view disparity: the focus range ", scan.min, " .. ", scan.max,
             " is empty");
    }
    const ViewDisparityMaps maps = atDivisor(given, grid, coding.divisor);
    const FocusRange range = viewDisparityCodeRange(scan);
    lfa::CodedMaps coded;
    coded.codeMin = range.min;
    coded.codeMax = range.max;
    coded.divisor = coding.divisor;
    if (coding.lossless) {
        coded.lossless = true;
        coded.stream.width = maps.width;
        coded.stream.height = maps.height;
        coded.stream.bitDepth = coding.bitDepth;
        coded.stream.range = codec::YuvRange::Full;
        coded.stream.referenceView = reference;
        const auto packetOf = [&](std::uint32_t view) {
            codec::EncodedPacket packet;
            packet.bytes = lfa::encodeLosslessMap(maps.maps.at(view), coded);
            packet.info = {codec::FrameType::Intra, view, 0, -1, std::uint32_t(packet.bytes.size())};
            return packet;
        };
        coded.packets.push_back(packetOf(reference));
        for (const std::uint32_t view : views) {
            if (view != reference) {
                coded.packets.push_back(packetOf(view));
            }
        }
        return coded;
    }
    const codec::EncodeSettings settings = viewDisparityEncodeSettings(maps.width, maps.height, coding);
    coded.stream.width = maps.width;
    coded.stream.height = maps.height;
    coded.stream.chroma = settings.chroma;
    coded.stream.bitDepth = settings.bitDepth;
    codec::SingleIEncoder encoder(lfa::quantiseMap(maps.maps.at(reference), coded), reference, settings);
    coded.stream = encoder.description();
    coded.packets.push_back(encoder.referencePacket());
    for (const std::uint32_t view : views) {
        if (view != reference) {
            coded.packets.push_back(encoder.encode(view, lfa::quantiseMap(maps.maps.at(view), coded)));
        }
    }
    return coded;
}

namespace {

// Every view's map of the stream `coded` (packets fetched by `fetch`); code 0 becomes -d0.
ViewDisparityMaps decodeStream(const lfa::CodedMaps& coded, const GridMetadata& grid,
                               const codec::PacketFetcher& fetch, const std::string& name) {
    std::vector<codec::PacketInfo> infos;
    std::vector<std::int32_t> packetOf(std::size_t(grid.viewCount()), -1);
    for (const codec::EncodedPacket& packet : coded.packets) {
        packetOf.at(packet.info.view) = std::int32_t(infos.size());
        infos.push_back(packet.info);
    }
    std::unique_ptr<codec::ViewDecoder> decoder;
    if (!coded.lossless) {
        decoder = std::make_unique<codec::ViewDecoder>(coded.stream, infos, fetch);
    }
    ViewDisparityMaps maps;
    maps.width = coded.stream.width;
    maps.height = coded.stream.height;
    maps.divisor = coded.divisor;
    const auto far = float(-grid.d0);
    for (std::uint32_t view = 0; view < std::uint32_t(grid.viewCount()); ++view) {
        const std::string what = concat(name, ": view disparity of view ", view % std::uint32_t(grid.columns),
                                        ",", view / std::uint32_t(grid.columns));
        if (packetOf[view] < 0) {
            fail(Errc::BadAsset, what, ": the section holds no map of it");
        }
        ImageF map = coded.lossless
                         ? lfa::decodeLosslessMap(fetch(std::uint32_t(packetOf[view])), coded, what)
                         : lfa::dequantiseMap(decoder->decode(view), coded, what);
        // Code 0 (exactly code min): at or beyond the far end of the code range, background included.
        for (float& d : map.data) {
            if (d == coded.codeMin) {
                d = far;
            }
        }
        maps.maps.push_back(std::move(map));
    }
    return maps;
}

} // namespace

ViewDisparityMaps decodeViewDisparity(const lfa::Reader& reader) {
    if (reader.isPartial()) {
        fail(Errc::InvalidArgument, reader.name(), ": a partial cook holds only its shard's view disparity");
    }
    return decodeStream(reader.viewDisparity(), reader.metadata().grid, reader.viewDisparityFetcher(),
                        reader.name());
}

ViewDisparityMaps decodeViewDisparity(const lfa::CodedMaps& coded, const GridMetadata& grid) {
    if (coded.packets.size() != std::size_t(grid.viewCount())) {
        fail(Errc::InvalidArgument, "view disparity: ", coded.packets.size(), " packets for ",
             grid.viewCount(), " views");
    }
    return decodeStream(
        coded, grid, [&coded](std::uint32_t index) { return coded.packets.at(index).bytes; },
        "view disparity");
}

DisparityError disparityError(const ViewDisparityMaps& truth, const ViewDisparityMaps& coded,
                              const FocusRange& scan) {
    if (truth.maps.size() != coded.maps.size() || coded.divisor % truth.divisor != 0 ||
        ceilDiv(truth.width, coded.divisor / truth.divisor) != coded.width ||
        ceilDiv(truth.height, coded.divisor / truth.divisor) != coded.height) {
        fail(Errc::InvalidArgument, "view disparity error: ", truth.maps.size(), " maps of ", truth.width,
             " x ", truth.height, " (1/", truth.divisor, ") against ", coded.maps.size(), " of ", coded.width,
             " x ", coded.height, " (1/", coded.divisor, ")");
    }
    // Every truth sample against the coded sample that holds its position: a coarser map's loss counts too.
    const int ratio = coded.divisor / truth.divisor;
    const float step = (scan.max - scan.min) / float(kScanSteps);
    const FocusRange range = viewDisparityCodeRange(scan);
    std::vector<float> errors;
    std::vector<float> silhouette;
    DisparityError e;
    double sum = 0.0;
    for (std::size_t v = 0; v < truth.maps.size(); ++v) {
        const ImageF& t = truth.maps[v];
        const ImageF& c = coded.maps[v];
        for (int y = 0; y < t.height; ++y) {
            for (int x = 0; x < t.width; ++x) {
                const float d = t.data[std::size_t(y) * t.width + x];
                const float decoded = c.data[std::size_t(y / ratio) * c.width + std::size_t(x / ratio)];
                if (d < scan.min || d > scan.max) {
                    const bool beyond = d < range.min || d > range.max;
                    e.beyondInside += beyond && decoded >= scan.min && decoded <= scan.max ? 1 : 0;
                    continue;
                }
                const float error = std::abs(decoded - d) / step;
                errors.push_back(error);
                sum += error;
                if (atSilhouette(t, x, y, step)) {
                    silhouette.push_back(error);
                }
            }
        }
    }
    e.samples = errors.size();
    e.silhouetteSamples = silhouette.size();
    e.mean = errors.empty() ? 0.0 : sum / double(errors.size());
    e.max = errors.empty() ? 0.0 : *std::max_element(errors.begin(), errors.end());
    e.silhouetteMax = silhouette.empty() ? 0.0 : *std::max_element(silhouette.begin(), silhouette.end());
    e.p99 = percentile(errors, 0.99);
    e.silhouetteP99 = percentile(silhouette, 0.99);
    return e;
}

} // namespace lf::cook
