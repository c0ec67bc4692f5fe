#include "Codec/VideoFileWriter.hpp"

#include "Core/Error.hpp"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

#include <unistd.h>

namespace lf::codec {
namespace {

std::string avError(int code) {
    char text[AV_ERROR_MAX_STRING_SIZE] = {};
    av_strerror(code, text, sizeof(text));
    return text;
}

void checkAv(int code, const char* what, const std::filesystem::path& file) {
    if (code < 0)
        fail(Errc::BadAsset, file.string(), ": ", what, " failed: ", avError(code));
}

} // namespace

struct VideoFileWriter::State {
    std::filesystem::path file;
    std::filesystem::path temporary;
    AVFormatContext* format = nullptr;
    AVCodecContext* codec = nullptr;
    AVStream* stream = nullptr;
    AVFrame* frame = nullptr;
    AVPacket* packet = nullptr;
    SwsContext* scaler = nullptr;
    std::string codecName;
    int width = 0;
    int height = 0;
    int frames = 0;
    bool finished = false;

    void drain(bool flush) {
        while (true) {
            const int result = avcodec_receive_packet(codec, packet);
            if (result == AVERROR(EAGAIN) || (flush && result == AVERROR_EOF))
                return;
            checkAv(result, "avcodec_receive_packet", file);
            av_packet_rescale_ts(packet, codec->time_base, stream->time_base);
            packet->stream_index = stream->index;
            checkAv(av_interleaved_write_frame(format, packet), "writing a video packet", file);
        }
    }

    ~State() {
        if (scaler)
            sws_freeContext(scaler);
        av_packet_free(&packet);
        av_frame_free(&frame);
        avcodec_free_context(&codec);
        if (format) {
            if (format->pb)
                avio_closep(&format->pb);
            avformat_free_context(format);
        }
        if (!finished && !temporary.empty()) {
            std::error_code ignored;
            std::filesystem::remove(temporary, ignored);
        }
    }
};

VideoFileWriter::VideoFileWriter(const std::filesystem::path& file, int width, int height, int fps,
                                 const std::string& codecChoice)
    : state_(std::make_unique<State>()) {
    av_log_set_level(AV_LOG_ERROR); // x264's statistics are not ours to print
    State& s = *state_;
    s.file = file;
    s.width = width;
    s.height = height;
    if (width <= 0 || height <= 0 || width % 2 || height % 2)
        fail(Errc::InvalidArgument, file.string(), ": video size ", width, "x", height,
             " must be even and positive");
    const AVCodec* encoder = nullptr;
    if (codecChoice == "auto" || codecChoice == "h264")
        encoder = avcodec_find_encoder_by_name("libx264");
    if (!encoder && codecChoice == "h264")
        fail(Errc::Unsupported, file.string(),
             ": this FFmpeg has no libx264 encoder (use --video-codec mpeg4)");
    if (!encoder)
        encoder = avcodec_find_encoder(AV_CODEC_ID_MPEG4);
    if (!encoder)
        fail(Errc::Unsupported, file.string(), ": this FFmpeg has neither a libx264 nor an MPEG-4 encoder");
    s.codecName = encoder->name;
    s.temporary = file;
    s.temporary += ".tmp-" + std::to_string(getpid()) + ".mp4";
    checkAv(avformat_alloc_output_context2(&s.format, nullptr, "mp4", s.temporary.c_str()),
            "creating the MP4 muxer", file);
    s.stream = avformat_new_stream(s.format, nullptr);
    s.codec = avcodec_alloc_context3(encoder);
    if (!s.stream || !s.codec)
        fail(Errc::OutOfMemory, file.string(), ": out of memory creating the video encoder");
    s.codec->width = width;
    s.codec->height = height;
    s.codec->time_base = AVRational{1, fps};
    s.codec->framerate = AVRational{fps, 1};
    s.codec->pix_fmt = AV_PIX_FMT_YUV420P;
    s.codec->gop_size = fps;
    s.codec->max_b_frames = 0;
    if (s.codecName == "libx264") {
        av_opt_set(s.codec->priv_data, "preset", "veryfast", 0);
        av_opt_set(s.codec->priv_data, "crf", "18", 0);
    } else {
        s.codec->bit_rate = std::int64_t(width) * height * fps / 4; // about 0.25 bit per pixel
    }
    if (s.format->oformat->flags & AVFMT_GLOBALHEADER)
        s.codec->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
    checkAv(avcodec_open2(s.codec, encoder, nullptr), "opening the encoder", file);
    checkAv(avcodec_parameters_from_context(s.stream->codecpar, s.codec), "configuring the stream", file);
    s.stream->time_base = s.codec->time_base;
    checkAv(avio_open(&s.format->pb, s.temporary.c_str(), AVIO_FLAG_WRITE), "opening the output file", file);
    checkAv(avformat_write_header(s.format, nullptr), "writing the MP4 header", file);
    s.frame = av_frame_alloc();
    s.packet = av_packet_alloc();
    if (!s.frame || !s.packet)
        fail(Errc::OutOfMemory, file.string(), ": out of memory creating video frames");
    s.frame->format = AV_PIX_FMT_YUV420P;
    s.frame->width = width;
    s.frame->height = height;
    checkAv(av_frame_get_buffer(s.frame, 0), "allocating a video frame", file);
    s.scaler = sws_getContext(width, height, AV_PIX_FMT_RGBA, width, height, AV_PIX_FMT_YUV420P, SWS_BICUBIC,
                              nullptr, nullptr, nullptr);
    if (!s.scaler)
        fail(Errc::Unsupported, file.string(), ": cannot create the RGBA -> YUV converter");
}

VideoFileWriter::~VideoFileWriter() = default;

void VideoFileWriter::add(const ImageRGBA8& image) {
    State& s = *state_;
    if (image.width != s.width || image.height != s.height)
        fail(Errc::InvalidArgument, s.file.string(), ": frame of ", image.width, "x", image.height, " in a ",
             s.width, "x", s.height, " video");
    checkAv(av_frame_make_writable(s.frame), "making a frame writable", s.file);
    const std::uint8_t* source[1] = {image.rgba.data()};
    const int stride[1] = {image.width * 4};
    sws_scale(s.scaler, source, stride, 0, image.height, s.frame->data, s.frame->linesize);
    s.frame->pts = s.frames++;
    checkAv(avcodec_send_frame(s.codec, s.frame), "encoding a frame", s.file);
    s.drain(false);
}

void VideoFileWriter::finish() {
    State& s = *state_;
    if (s.finished)
        return;
    checkAv(avcodec_send_frame(s.codec, nullptr), "flushing the encoder", s.file);
    s.drain(true);
    checkAv(av_write_trailer(s.format), "writing the MP4 trailer", s.file);
    avio_closep(&s.format->pb);
    std::error_code error;
    std::filesystem::rename(s.temporary, s.file, error);
    if (error)
        fail(Errc::BadAsset, s.file.string(),
             ": cannot move the finished video into place: ", error.message());
    s.finished = true;
}

const std::string& VideoFileWriter::codecName() const {
    return state_->codecName;
}
int VideoFileWriter::frameCount() const {
    return state_->frames;
}

} // namespace lf::codec
