#include "Cook/QualitySearch.hpp"

#include "Codec/SingleIEncoder.hpp"
#include "Codec/ViewDecoder.hpp"
#include "Codec/YuvConversion.hpp"
#include "Core/Error.hpp"
#include "Core/Metrics.hpp"
#include "Render/CpuRenderer.hpp"
#include "Render/Evaluation.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

namespace lf::cook {

namespace {

// The sample is 3 x 3 inputs `stride` views apart and the 2 x 2 novel views between them: stride 4, the
// datasets' protocol stride (../shared/datasets/README.md), where its 9 x 9 window fits the grid, else stride
// 2 on up to 5 x 5. Measured (docs/benchmarks.md "Which sample the search renders"): on lego the stride-2
// sample read 0.46 dB at CRF 18 / 10-bit where the stride-4 protocol loses 0.03 dB; the stride-4 sample
// chooses CRF 24 / 10-bit (68 % of the bytes, -0.23 dB), and on cotton the same CRF 2 / 10-bit as before.
constexpr int kWideStride = 4;
constexpr int kWideSide = 2 * kWideStride + 1;
constexpr int kSampleSide = 5; // the stride-2 window's most views across and down
// The novel views are rendered over the views' central kRenderSide² px at most (the CPU reference's cost,
// not the codec's, bounds the search: 4 views of 256² cost seconds, of 960 x 640 nearly ten times that),
// with the block radius of the whole view.
constexpr int kRenderSide = 256;
// Bisection stops when the largest CRF within the target is known to within this many steps (each step
// moves the loss by a few hundredths of a dB, about the sample's own noise).
constexpr int kCrfTolerance = 2;

int sampleStride(const GridMetadata& grid) {
    return grid.columns >= kWideSide && grid.rows >= kWideSide ? kWideStride : 2;
}

// Views across (or down) a sample window of a grid side `n`: 9 at stride 4; at stride 2 min(5, n), odd, and
// 0 when n < 3.
int windowSide(int n, int stride) {
    if (stride == kWideStride) {
        return kWideSide;
    }
    const int side = std::min(kSampleSide, n);
    return side < 3 ? 0 : side - (side % 2 == 0 ? 1 : 0);
}

// The window's first column (or row): centred on the reference, moved inside the grid.
int windowStart(int reference, int side, int n) {
    return std::clamp(reference - side / 2, 0, n - side);
}

struct Window {
    int column = 0, row = 0, columns = 0, rows = 0, stride = 2;
    std::uint32_t gridView(int c, int r, const GridMetadata& grid) const {
        return std::uint32_t((row + r) * grid.columns + (column + c));
    }
};

Window sampleWindow(const GridMetadata& grid, std::uint32_t reference) {
    Window window;
    window.stride = sampleStride(grid);
    window.columns = windowSide(grid.columns, window.stride);
    window.rows = windowSide(grid.rows, window.stride);
    if (window.columns == 0 || window.rows == 0) {
        fail(Errc::InvalidArgument, "--quality auto: a ", grid.columns, " x ", grid.rows,
             " grid has no novel view between its views to measure (it needs 3 columns and 3 rows); give "
             "--crf");
    }
    window.column = windowStart(int(reference) % grid.columns, window.columns, grid.columns);
    window.row = windowStart(int(reference) / grid.columns, window.rows, grid.rows);
    return window;
}

// The central crop of a view that the sample renders.
struct Crop {
    int x = 0, y = 0, width = 0, height = 0;
};

Crop renderCrop(const GridMetadata& grid) {
    Crop crop;
    crop.width = std::min(grid.width, kRenderSide);
    crop.height = std::min(grid.height, kRenderSide);
    crop.x = (grid.width - crop.width) / 2;
    crop.y = (grid.height - crop.height) / 2;
    return crop;
}

ImageRGBA8 cropped(const ImageRGBA8& view, const Crop& crop) {
    ImageRGBA8 out(crop.width, crop.height);
    for (int y = 0; y < crop.height; ++y) {
        const std::uint8_t* row = view.pixel(crop.x, crop.y + y);
        std::copy(row, row + std::size_t(crop.width) * 4, out.pixel(0, y));
    }
    return out;
}

// The window's views, cropped, as a light field of its own (the grid's camera, fewer and smaller views),
// with the focus range its uncooked views give, so the uncooked and decoded renders scan the same
// hypotheses.
LightField windowLightField(const LightField& lightField, const Window& window, const Crop& crop) {
    const GridMetadata& grid = lightField.grid;
    LightField sample;
    sample.grid = grid;
    sample.grid.columns = window.columns;
    sample.grid.rows = window.rows;
    sample.grid.width = crop.width;
    sample.grid.height = crop.height;
    for (int r = 0; r < window.rows; ++r) {
        for (int c = 0; c < window.columns; ++c) {
            const ImageRGBA8& view = lightField.views.at(window.gridView(c, r, grid));
            if (view.width != grid.width || view.height != grid.height) {
                fail(Errc::InvalidArgument, "--quality auto: sample view ", window.column + c, ",",
                     window.row + r, " is not loaded");
            }
            sample.views.push_back(cropped(view, crop));
        }
    }
    if (!sample.grid.focusRange) {
        sample.grid.focusRange = CpuRenderer(sample).automaticRange();
    }
    return sample;
}

class SampleMeasure {
public:
    SampleMeasure(const LightField& lightField, std::uint32_t reference, const Window& window)
        : lightField_(lightField), reference_(reference), window_(window), crop_(renderCrop(lightField.grid)),
          sample_(windowLightField(lightField, window, crop_)) {
        // The defaults, with the block radius the whole view would get (it scales with the view's size).
        focus_.blockRadius = blockRadiusFor(FocusSettings{}, lightField.grid.width, lightField.grid.height);
        uncookedPsnr_ = meanRenderedPsnr(sample_);
    }

    // Encodes the reference and the window's inputs at `settings`, decodes them, renders the novel views.
    QualityCandidate measure(const codec::EncodeSettings& settings) const {
        const GridMetadata& grid = lightField_.grid;
        codec::SingleIEncoder encoder(lightField_.views.at(reference_), reference_, settings);
        std::vector<codec::EncodedPacket> packets{encoder.referencePacket()};
        std::vector<std::pair<int, int>> inputs; // window positions
        for (int r = 0; r < window_.rows; r += window_.stride) {
            for (int c = 0; c < window_.columns; c += window_.stride) {
                inputs.emplace_back(c, r);
                const std::uint32_t view = window_.gridView(c, r, grid);
                if (view != reference_) {
                    packets.push_back(encoder.encode(view, lightField_.views[view]));
                }
            }
        }
        QualityCandidate candidate;
        candidate.crf = settings.crf;
        candidate.bitDepth = settings.bitDepth;
        std::vector<codec::PacketInfo> infos;
        for (const codec::EncodedPacket& packet : packets) {
            infos.push_back(packet.info);
            candidate.sampleBytes += packet.bytes.size();
        }
        const codec::StreamDescription& stream = encoder.description();
        codec::ViewDecoder decoder(stream, infos,
                                   [&packets](std::uint32_t index) { return packets.at(index).bytes; });
        LightField decoded = sample_;
        double psnrSum = 0.0;
        for (const auto& [c, r] : inputs) {
            const std::uint32_t view = window_.gridView(c, r, grid);
            const ImageRGBA8 rgba = codec::yuvToRgb(decoder.decode(view), stream.matrix, stream.range);
            psnrSum += std::min(psnr(toFloat(rgba), toFloat(lightField_.views[view])), 100.0);
            decoded.views[std::size_t(r * window_.columns + c)] = cropped(rgba, crop_);
        }
        candidate.decodedPsnr = psnrSum / double(inputs.size());
        candidate.lossDb = lossDb(meanRenderedPsnr(decoded));
        return candidate;
    }

private:
    double meanRenderedPsnr(const LightField& sample) const {
        const EvaluationResult result = evaluateStride(
            sample, window_.stride,
            [](const LightField& inputs) { return std::make_unique<CpuRenderer>(inputs); }, focus_);
        return result.meanPsnr;
    }
    // A render identical to its target is +infinity dB: no loss only when the decoded one is too.
    double lossDb(double decodedPsnr) const {
        if (std::isinf(uncookedPsnr_)) {
            return std::isinf(decodedPsnr) ? 0.0 : std::numeric_limits<double>::infinity();
        }
        return uncookedPsnr_ - decodedPsnr;
    }
    const LightField& lightField_;
    std::uint32_t reference_;
    Window window_;
    Crop crop_;
    LightField sample_;
    FocusSettings focus_;
    double uncookedPsnr_ = 0.0;
};

} // namespace

std::vector<std::uint32_t> qualitySampleViews(const GridMetadata& grid, std::uint32_t reference) {
    if (windowSide(grid.columns, 2) == 0 || windowSide(grid.rows, 2) == 0) {
        return {};
    }
    const Window window = sampleWindow(grid, reference);
    std::vector<std::uint32_t> views;
    for (int r = 0; r < window.rows; ++r) {
        for (int c = 0; c < window.columns; ++c) {
            views.push_back(window.gridView(c, r, grid));
        }
    }
    if (std::find(views.begin(), views.end(), reference) == views.end()) {
        views.push_back(reference);
        std::sort(views.begin(), views.end());
    }
    return views;
}

QualityChoice chooseQuality(const LightField& lightField, std::uint32_t reference,
                            const codec::EncodeSettings& base, double maxLossDb,
                            const ProgressCallback& progress, std::span<const int> bitDepths) {
    static constexpr int kBitDepths[] = {8, 10};
    if (bitDepths.empty()) {
        bitDepths = kBitDepths;
    }
    if (base.scheme != codec::Scheme::SingleI) {
        fail(Errc::InvalidArgument, "--quality auto needs the single-i scheme; give --crf");
    }
    const Window window = sampleWindow(lightField.grid, reference);
    const int maxCrf = codec::maxCrf(base.codec);
    // At most per bit depth: a bisection of 1..maxCrf down to kCrfTolerance, and CRF 1 when it ends there.
    const int bisections = int(std::ceil(std::log2(double(maxCrf) / kCrfTolerance)));
    const int total = int(bitDepths.size()) * (1 + bisections);
    reportProgress(progress, 0, total);
    const SampleMeasure measure(lightField, reference, window);

    QualityChoice choice;
    choice.maxLossDb = maxLossDb;
    std::optional<QualityCandidate> best;   // the fewest bytes within the target
    std::optional<QualityCandidate> lowest; // the lowest loss, should none be within it
    const auto tryCandidate = [&](int crf, int bitDepth) {
        codec::EncodeSettings settings = base;
        settings.crf = crf;
        settings.bitDepth = bitDepth;
        const QualityCandidate candidate = measure.measure(settings);
        choice.tried.push_back(candidate);
        reportProgress(progress, std::min(int(choice.tried.size()), total - 1), total);
        if (!lowest || candidate.lossDb < lowest->lossDb) {
            lowest = candidate;
        }
        const bool within = candidate.lossDb <= maxLossDb && candidate.decodedPsnr >= kMinDecodedPsnr;
        if (within && (!best || candidate.sampleBytes < best->sampleBytes)) {
            best = candidate;
        }
        return within;
    };
    for (const int bitDepth : bitDepths) {
        // The largest CRF within the target lies in [within, beyond); CRF 1 is measured only if the bisection
        // comes down to it. The candidate kept is `within`, so the result is on the safe side of the target.
        int within = 0, beyond = maxCrf + 1;
        while (beyond - within > kCrfTolerance) {
            const int crf = (within + beyond) / 2;
            (tryCandidate(crf, bitDepth) ? within : beyond) = crf;
        }
        if (within == 0) {
            tryCandidate(1, bitDepth); // within the target or not, the best this bit depth does
        }
    }
    reportProgress(progress, total, total);
    const QualityCandidate& chosen = best ? *best : *lowest;
    choice.met = best.has_value();
    choice.lossDb = chosen.lossDb;
    choice.encode = base;
    choice.encode.crf = chosen.crf;
    choice.encode.bitDepth = chosen.bitDepth;
    return choice;
}

} // namespace lf::cook
