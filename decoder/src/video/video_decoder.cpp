#include "v3c/decoder/video/video_decoder.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <memory>
#include <vector>

#include "av_handles.hpp"
#include "v3c/decoder/video/annexb_split.hpp"
#include "v3c/decoder/video/hevc_tool_support.hpp"
#include "v3c/decoder/video/picture_limits.hpp"
#include "v3c/parser/annexb.hpp"
#include "v3c/syntax/video/hevc_tools.hpp"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavutil/error.h>
#include <libavutil/pixdesc.h>
}

namespace v3c::video {
namespace {

Status fail(const std::string& what, const std::string& message) {
  return Status(Error{what + ": " + message, {}, 0});
}

// Pictures the stream codes: VCL NAL units (types 0 to 31) starting a picture
// (first_slice_segment_in_pic_flag, the first bit after the 2-byte header).
uint64_t coded_pictures(std::span<const std::span<const uint8_t>> nal_units) {
  uint64_t n = 0;
  for (auto nal : nal_units) {
    if (nal.size() < 3) continue;
    const unsigned type = (nal[0] >> 1) & 0x3f;
    if (type < 32 && (nal[2] & 0x80)) ++n;
  }
  return n;
}

Status to_picture(const AVFrame& f, uint64_t index, const std::string& what, Picture& out) {
  const auto format = static_cast<AVPixelFormat>(f.format);
  const AVPixFmtDescriptor* d = av_pix_fmt_desc_get(format);
  if (!d || (d->flags & AV_PIX_FMT_FLAG_RGB) || (d->flags & AV_PIX_FMT_FLAG_PAL) ||
      (d->nb_components > 1 && !(d->flags & AV_PIX_FMT_FLAG_PLANAR)) ||
      (d->nb_components != 1 && d->nb_components != 3) || d->comp[0].depth > 16)
    return fail(what,
                std::string("unexpected decoded picture format ") + (d ? d->name : "unknown"));
  // `out` is reused from picture to picture, its planes pointing into `f`.
  out.index = index;
  if (d->nb_components == 1) {
    out.chroma_format = ChromaFormat::yuv400;
  } else if (d->log2_chroma_w == 1 && d->log2_chroma_h == 1) {
    out.chroma_format = ChromaFormat::yuv420;
  } else if (d->log2_chroma_w == 1 && d->log2_chroma_h == 0) {
    out.chroma_format = ChromaFormat::yuv422;
  } else if (d->log2_chroma_w == 0 && d->log2_chroma_h == 0) {
    out.chroma_format = ChromaFormat::yuv444;
  } else {
    return fail(what, std::string("unexpected chroma subsampling in ") + d->name);
  }
  // Little-endian samples (and bytes) are handed on in place, in the frame's buffers; only
  // big-endian wide samples are rearranged into the plane's own storage.
  const bool big_endian = (d->flags & AV_PIX_FMT_FLAG_BE) != 0;
  out.planes.resize(static_cast<size_t>(d->nb_components));
  for (int c = 0; c < d->nb_components; ++c) {
    Plane& p = out.planes[static_cast<size_t>(c)];
    p.bit_depth = static_cast<uint8_t>(d->comp[c].depth);
    const int shift_w = c == 0 ? 0 : d->log2_chroma_w;
    const int shift_h = c == 0 ? 0 : d->log2_chroma_h;
    p.width = static_cast<uint32_t>(-((-f.width) >> shift_w));
    p.height = static_cast<uint32_t>(-((-f.height) >> shift_h));
    const int plane_index = d->comp[c].plane;
    const int linesize = f.linesize[plane_index];
    if (linesize < 0 || static_cast<size_t>(linesize) < p.row_bytes())
      return fail(what, "unexpected line size in the decoded picture");
    if (!big_endian || p.bit_depth <= 8) {
      p.data = f.data[plane_index];
      p.stride = static_cast<size_t>(linesize);
      continue;
    }
    p.stride = p.row_bytes();
    p.storage.resize(p.stride * p.height);
    for (uint32_t y = 0; y < p.height; ++y) {
      const uint8_t* row = f.data[plane_index] + size_t{y} * static_cast<size_t>(linesize);
      uint8_t* dst = p.storage.data() + size_t{y} * p.stride;
      for (uint32_t x = 0; x < p.width; ++x) {
        dst[2 * x] = row[2 * x + 1];
        dst[2 * x + 1] = row[2 * x];
      }
    }
    p.data = p.storage.data();
  }
  return {};
}

// Feeds access units to the decoder and hands on the pictures it returns.
class Session {
 public:
  Session(const std::string& what, const PictureFn& on_picture, DecodeOptions options)
      : what_(what), on_picture_(on_picture), options_(options) {}

  Status open() {
    const AVCodec* codec = avcodec_find_decoder(AV_CODEC_ID_HEVC);
    if (!codec) return fail(what_, "the linked libavcodec has no HEVC decoder");
    context_.reset(avcodec_alloc_context3(codec));
    parser_.reset(av_parser_init(AV_CODEC_ID_HEVC));
    packet_.reset(av_packet_alloc());
    frame_.reset(av_frame_alloc());
    if (!context_ || !parser_ || !packet_ || !frame_) return fail(what_, "out of memory");
    context_->thread_count = 1;
    context_->err_recognition = AV_EF_EXPLODE;
    // A backstop for the SPS check: every picture format takes at least a byte a sample.
    context_->max_pixels =
        static_cast<int64_t>(std::min<uint64_t>(options_.limits.max_frame_memory, INT64_MAX));
    picture_start_ = Clock::now();
    if (int e = avcodec_open2(context_.get(), codec, nullptr); e < 0)
      return fail(what_, "cannot open the HEVC decoder: " + av_message(e));
    return {};
  }

  Status run(std::span<const uint8_t> stream) {
    std::vector<uint8_t> padded(stream.size() + AV_INPUT_BUFFER_PADDING_SIZE, 0);
    std::copy(stream.begin(), stream.end(), padded.begin());
    const uint8_t* data = padded.data();
    size_t left = stream.size();
    bool flushed_parser = false;
    while (!stopped_ && !flushed_parser) {
      const int chunk = left > (1u << 20) ? (1 << 20) : static_cast<int>(left);
      uint8_t* au = nullptr;
      int au_size = 0;
      const int used = av_parser_parse2(parser_.get(), context_.get(), &au, &au_size, data, chunk,
                                        AV_NOPTS_VALUE, AV_NOPTS_VALUE, 0);
      if (used < 0) return fail(what_, "cannot split the stream into access units");
      data += used;
      left -= static_cast<size_t>(used);
      if (chunk == 0) flushed_parser = true;
      if (au_size > 0) {
        packet_->data = au;
        packet_->size = au_size;
        TRY(send(packet_.get()));
        ++access_units_;
      }
    }
    if (!stopped_) TRY(send(nullptr));
    return {};
  }

  uint64_t pictures() const { return index_; }
  bool stopped() const { return stopped_; }

 private:
  using Clock = std::chrono::steady_clock;

  // libavcodec cannot be interrupted inside a call, so the deadline is checked after each.
  Status check_time() const {
    const std::chrono::duration<double> spent = Clock::now() - picture_start_;
    if (spent.count() <= options_.limits.max_frame_time) return {};
    return fail(what_, fmt::format("picture {} (access unit {}) took {:.3f} s to decode, over the "
                                   "limit of {} s (raise it with {})",
                                   index_, access_units_, spent.count(),
                                   options_.limits.max_frame_time, kMaxFrameTimeOption));
  }

  Status send(const AVPacket* packet) {
    int e = avcodec_send_packet(context_.get(), packet);
    if (e < 0 && e != AVERROR_EOF)
      return fail(what_, "decoding access unit " + std::to_string(access_units_) +
                             " failed: " + av_message(e));
    TRY(check_time());
    while (!stopped_) {
      e = avcodec_receive_frame(context_.get(), frame_.get());
      TRY(check_time());
      if (e == AVERROR(EAGAIN) || e == AVERROR_EOF) break;
      if (e < 0)
        return fail(what_,
                    "decoding picture " + std::to_string(index_) + " failed: " + av_message(e));
      if (frame_->decode_error_flags != 0)
        return fail(what_, "picture " + std::to_string(index_) + " decoded with errors");
      Status st = to_picture(*frame_, index_, what_, picture_);
      const bool go_on = st.ok() && on_picture_(picture_);
      av_frame_unref(frame_.get());
      TRY(st);
      ++index_;
      picture_start_ = Clock::now();
      if (!go_on || (options_.max_pictures && index_ >= options_.max_pictures)) stopped_ = true;
    }
    return {};
  }

  std::string what_;
  Picture picture_;  // the picture handed on, pointing into frame_
  const PictureFn& on_picture_;
  DecodeOptions options_;
  CodecHandle context_;
  ParserHandle parser_;
  PacketHandle packet_;
  FrameHandle frame_;
  uint64_t access_units_ = 0;
  uint64_t index_ = 0;
  bool stopped_ = false;
  Clock::time_point picture_start_;  // when decoding of picture index_ began
};

const char* unit_type_name(uint8_t t) {
  switch (t) {
    case V3C_OVD:
      return "OVD";
    case V3C_GVD:
      return "GVD";
    case V3C_AVD:
      return "AVD";
    case V3C_PVD:
      return "PVD";
    default:
      return "non-video";
  }
}

}  // namespace

bool is_not_supported(const Status& status) {
  return !status.ok() && status.error().message.find("not supported") != std::string::npos;
}

std::string describe_unit(const V3cUnitHeader& h) {
  std::string s = std::string(unit_type_name(h.vuh_unit_type)) + " unit (atlas " +
                  std::to_string(h.vuh_atlas_id);
  if (h.vuh_unit_type == V3C_AVD) s += ", attribute " + std::to_string(h.vuh_attribute_index);
  if (h.vuh_unit_type == V3C_AVD || h.vuh_unit_type == V3C_GVD)
    s += ", map " + std::to_string(h.vuh_map_index);
  return s + ")";
}

Status decode_annex_b(std::span<const uint8_t> stream, VideoCodec codec, const std::string& what,
                      const PictureFn& on_picture, DecodeOptions options) {
  if (codec != VideoCodec::hevc)
    return fail(what, std::string("video codec ") + to_string(codec) +
                          " is not supported (this decoder decodes HEVC only)");
  const std::vector<std::span<const uint8_t>> nal_units = split_annex_b(stream);
  Status tools_status;
  const std::vector<std::string> tools =
      hevc_tools_enabled(nal_units, tools_status, options.limits);
  if (!tools_status.ok())
    return fail(what, "cannot read the parameter sets: " + tools_status.error().message);
  const std::vector<std::string> missing = unsupported_tools(tools);
  if (!missing.empty()) {
    std::string list;
    for (const std::string& t : missing) list += (list.empty() ? "" : ", ") + t;
    return fail(what, "not supported: " + list + " (libavcodec " + libavcodec_version() + ")");
  }
  TRY(check_picture_limits(nal_units, options.limits, what));

  Session session(what, on_picture, options);
  TRY(session.open());
  TRY(session.run(stream));
  const uint64_t coded = coded_pictures(nal_units);
  if (!session.stopped() && session.pictures() != coded)
    return fail(what, "decoded " + std::to_string(session.pictures()) + " pictures of the " +
                          std::to_string(coded) + " the stream codes");
  return {};
}

Status decode_unit(const V3cUnit& unit, const PictureFn& on_picture, DecodeOptions options) {
  const std::string what = describe_unit(unit.header);
  if (!is_video_unit(unit.header.vuh_unit_type)) return fail(what, "not a video unit");
  return decode_annex_b(to_annex_b(unit.video), unit.video.codec, what, on_picture, options);
}

}  // namespace v3c::video
