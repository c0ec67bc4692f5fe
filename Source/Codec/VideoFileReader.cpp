#include "Codec/VideoFileReader.hpp"

#include "Core/Error.hpp"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libswscale/swscale.h>
}

#include <memory>

namespace lf::codec {
namespace {

struct Reader {
    AVFormatContext* format = nullptr;
    AVCodecContext* codec = nullptr;
    AVFrame* frame = nullptr;
    AVPacket* packet = nullptr;
    SwsContext* scaler = nullptr;
    ~Reader() {
        if (scaler)
            sws_freeContext(scaler);
        av_packet_free(&packet);
        av_frame_free(&frame);
        avcodec_free_context(&codec);
        avformat_close_input(&format);
    }
};

void check(int code, const char* what, const std::filesystem::path& file) {
    if (code < 0) {
        char text[AV_ERROR_MAX_STRING_SIZE] = {};
        av_strerror(code, text, sizeof(text));
        fail(Errc::BadAsset, file.string(), ": ", what, " failed: ", text);
    }
}

} // namespace

std::vector<ImageRGBA8> readVideoFrames(const std::filesystem::path& file) {
    Reader r;
    check(avformat_open_input(&r.format, file.c_str(), nullptr, nullptr), "opening the video", file);
    check(avformat_find_stream_info(r.format, nullptr), "reading the stream info", file);
    const AVCodec* decoder = nullptr;
    const int stream = av_find_best_stream(r.format, AVMEDIA_TYPE_VIDEO, -1, -1, &decoder, 0);
    check(stream, "finding a video stream", file);
    r.codec = avcodec_alloc_context3(decoder);
    r.frame = av_frame_alloc();
    r.packet = av_packet_alloc();
    if (!r.codec || !r.frame || !r.packet)
        fail(Errc::OutOfMemory, file.string(), ": out of memory reading the video");
    check(avcodec_parameters_to_context(r.codec, r.format->streams[stream]->codecpar),
          "configuring the decoder", file);
    check(avcodec_open2(r.codec, decoder, nullptr), "opening the decoder", file);

    std::vector<ImageRGBA8> frames;
    auto receive = [&] {
        while (avcodec_receive_frame(r.codec, r.frame) == 0) {
            ImageRGBA8 image(r.frame->width, r.frame->height);
            r.scaler = sws_getCachedContext(r.scaler, r.frame->width, r.frame->height,
                                            AVPixelFormat(r.frame->format), image.width, image.height,
                                            AV_PIX_FMT_RGBA, SWS_BICUBIC, nullptr, nullptr, nullptr);
            if (!r.scaler)
                fail(Errc::Unsupported, file.string(), ": cannot convert its frames to RGBA");
            std::uint8_t* target[1] = {image.rgba.data()};
            const int stride[1] = {image.width * 4};
            sws_scale(r.scaler, r.frame->data, r.frame->linesize, 0, r.frame->height, target, stride);
            frames.push_back(std::move(image));
        }
    };
    while (av_read_frame(r.format, r.packet) >= 0) {
        if (r.packet->stream_index == stream)
            check(avcodec_send_packet(r.codec, r.packet), "decoding a packet", file);
        av_packet_unref(r.packet);
        receive();
    }
    check(avcodec_send_packet(r.codec, nullptr), "flushing the decoder", file);
    receive();
    return frames;
}

} // namespace lf::codec
