// Writes the fuzz target's seed corpus into the folder given: valid .lfa files (synthetic packets with
// and without focus maps, with view disparity, a synthetic partial cook, real VP9 streams with and without
// coded focus maps, a real partial cook) in file mode, and every real packet in packet mode. Generated at
// build time, so no binary seeds are committed.
#include "Asset/Lfa/LfaWriter.hpp"
#include "Asset/LfaFixtures.hpp"
#include "Core/ImageIO.hpp"
#include "FuzzInputs.hpp"

#include <cstdio>
#include <exception>
#include <filesystem>

namespace {

void writeSeed(const std::filesystem::path& folder, const std::string& name, std::uint8_t mode,
               const std::vector<std::uint8_t>& body) {
    std::vector<std::uint8_t> bytes{mode};
    bytes.insert(bytes.end(), body.begin(), body.end());
    lf::writeFileAtomically(folder / name, bytes);
}

} // namespace

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: lf_fuzz_seeds FOLDER\n");
        return 2;
    }
    try {
        using namespace lf;
        const std::filesystem::path folder = argv[1];
        std::filesystem::create_directories(folder);
        writeSeed(folder, "synthetic.lfa", fuzz::kFileMode, lfa::serialize(test::syntheticContents(3, 2)));
        writeSeed(folder, "synthetic-maps.lfa", fuzz::kFileMode,
                  lfa::serialize(test::syntheticContents(3, 3, true)));
        lfa::Contents disparity = test::syntheticContents(3, 2);
        disparity.viewDisparity =
            test::syntheticViewDisparity(disparity.metadata.grid, disparity.metadata.stream.referenceView);
        writeSeed(folder, "synthetic-view-disparity.lfa", fuzz::kFileMode, lfa::serialize(disparity));
        writeSeed(folder, "synthetic-partial.lfp", fuzz::kFileMode,
                  lfa::serialize(test::syntheticPartial(3, 2, 2, 2, {4, 5}, {1}, true)));
        writeSeed(folder, "real-coded-maps.lfa", fuzz::kFileMode,
                  lfa::serialize(fuzz::realContentsWithMaps()));
        writeSeed(folder, "real-partial.lfp", fuzz::kFileMode, lfa::serialize(fuzz::realPartial()));
        for (const auto videoCodec : {codec::VideoCodec::Vp9, codec::VideoCodec::Hevc}) {
            const bool isHevc = videoCodec == codec::VideoCodec::Hevc;
            const std::string name = isHevc ? "hevc" : "vp9";
            const lfa::Contents real = fuzz::realContents(videoCodec);
            writeSeed(folder, "real-" + name + ".lfa", fuzz::kFileMode, lfa::serialize(real));
            for (std::size_t i = 0; i < real.packets.size(); ++i) {
                std::vector<std::uint8_t> body{std::uint8_t(i | (isHevc ? 0x80u : 0u))};
                body.insert(body.end(), real.packets[i].bytes.begin(), real.packets[i].bytes.end());
                writeSeed(folder, "packet-" + name + "-" + std::to_string(i), fuzz::kPacketMode, body);
            }
        }
    } catch (const std::exception& error) {
        std::fprintf(stderr, "lf_fuzz_seeds: %s\n", error.what());
        return 1;
    }
    return 0;
}
