#include "core/vision/image_file.h"

#include <cctype>
#include <optional>
#include <string>

#include <opencv2/imgcodecs.hpp>

#include "core/common/input_file.h"

namespace needlesteer::vision {
namespace {

struct Bytes {
    const unsigned char* data;
    std::size_t size;

    bool has(std::size_t offset, std::size_t n) const {
        return offset <= size && n <= size - offset;
    }
    std::uint32_t be16(std::size_t at) const {
        return static_cast<std::uint32_t>(data[at]) << 8 | data[at + 1];
    }
    std::uint32_t be32(std::size_t at) const { return be16(at) << 16 | be16(at + 2); }
    std::uint32_t le16(std::size_t at) const {
        return static_cast<std::uint32_t>(data[at + 1]) << 8 | data[at];
    }
    std::uint32_t le32(std::size_t at) const { return le16(at + 2) << 16 | le16(at); }
};

struct Size {
    std::int64_t width;
    std::int64_t height;
};

// PNG: the IHDR chunk comes first, width and height big-endian at 16 and 20.
std::optional<Size> pngSize(const Bytes& b) {
    if (!b.has(0, 24) || b.be32(12) != 0x49484452U /* IHDR */) {
        return std::nullopt;
    }
    return Size{b.be32(16), b.be32(20)};
}

// PNG: every chunk declares its length, and a decoder trusts it: libpng buffers a text
// chunk whole, so a chunk claiming 2 GB in a 200-byte file allocates 2 GB. The chunks from
// the signature to IEND must each fit in the bytes that follow; empty when they do (a file
// that merely ends early is the decoder's to refuse).
std::string pngChunkProblem(const Bytes& b) {
    std::size_t at = 8;
    while (b.has(at, 8)) {
        const std::uint32_t length = b.be32(at);
        std::string type;
        for (std::size_t i = 0; i < 4; ++i) {
            const unsigned char c = b.data[at + 4 + i];
            type += std::isalpha(c) != 0 ? static_cast<char>(c) : '?';
        }
        if (!b.has(at + 8, static_cast<std::size_t>(length) + 4)) {
            return "chunk '" + type + "' at byte " + std::to_string(at) + " claims " +
                   std::to_string(length) + " bytes; the file has " +
                   std::to_string(b.size - at - 8) + " left after its header";
        }
        if (type == "IEND") {
            break;
        }
        at += 12 + static_cast<std::size_t>(length);
    }
    return {};
}

// JPEG: the segments after SOI up to the first start-of-frame marker (SOF0-SOF15 but DHT,
// JPG and DAC), whose height and width follow its length and precision.
std::optional<Size> jpegSize(const Bytes& b) {
    std::size_t at = 2;
    while (b.has(at, 4)) {
        if (b.data[at] != 0xFF) {
            return std::nullopt;
        }
        const unsigned marker = b.data[at + 1];
        if (marker == 0xFF) {  // fill byte
            ++at;
            continue;
        }
        if (marker == 0xD8 || (marker >= 0xD0 && marker <= 0xD7) || marker == 0x01) {
            at += 2;  // markers without a length
            continue;
        }
        const std::size_t length = b.be16(at + 2);
        if (length < 2) {
            return std::nullopt;
        }
        const bool sof =
            marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC;
        if (sof) {
            if (!b.has(at + 4, 5)) {
                return std::nullopt;
            }
            return Size{b.be16(at + 7), b.be16(at + 5)};
        }
        if (marker == 0xD9 || marker == 0xDA) {
            return std::nullopt;  // end of image or scan data before any frame header
        }
        at += 2 + length;
    }
    return std::nullopt;
}

// BMP: BITMAPINFOHEADER (or later) width and height, little-endian signed at 18 and 22; a
// negative height is a top-down bitmap. The old 12-byte core header has 16-bit sizes.
std::optional<Size> bmpSize(const Bytes& b) {
    if (!b.has(0, 26)) {
        return std::nullopt;
    }
    if (b.le32(14) == 12) {
        return Size{b.le16(18), b.le16(20)};
    }
    const auto w = static_cast<std::int32_t>(b.le32(18));
    const auto h = static_cast<std::int32_t>(b.le32(22));
    return Size{w, h < 0 ? -static_cast<std::int64_t>(h) : h};
}

// TIFF: tags 256 (ImageWidth) and 257 (ImageLength) of the first image file directory.
std::optional<Size> tiffSize(const Bytes& b) {
    if (!b.has(0, 8)) {
        return std::nullopt;
    }
    const bool little = b.data[0] == 'I';
    const auto u16 = [&](std::size_t at) { return little ? b.le16(at) : b.be16(at); };
    const auto u32 = [&](std::size_t at) { return little ? b.le32(at) : b.be32(at); };
    const std::size_t ifd = u32(4);
    if (!b.has(ifd, 2)) {
        return std::nullopt;
    }
    const std::size_t entries = u16(ifd);
    std::int64_t width = -1;
    std::int64_t height = -1;
    for (std::size_t i = 0; i < entries; ++i) {
        const std::size_t e = ifd + 2 + 12 * i;
        if (!b.has(e, 12)) {
            return std::nullopt;
        }
        const unsigned tag = u16(e);
        const unsigned type = u16(e + 2);
        const std::int64_t value = type == 3 ? u16(e + 8) : u32(e + 8);  // SHORT or LONG
        if (tag == 256) {
            width = value;
        } else if (tag == 257) {
            height = value;
        }
    }
    if (width < 0 || height < 0) {
        return std::nullopt;
    }
    return Size{width, height};
}

// PNM (P1-P6): whitespace-separated ASCII width and height after the magic, '#' comments.
std::optional<Size> pnmSize(const Bytes& b) {
    std::size_t at = 2;
    std::int64_t values[2] = {-1, -1};
    for (std::int64_t& v : values) {
        for (;;) {
            while (at < b.size && std::isspace(b.data[at])) {
                ++at;
            }
            if (at < b.size && b.data[at] == '#') {
                while (at < b.size && b.data[at] != '\n') {
                    ++at;
                }
                continue;
            }
            break;
        }
        if (at >= b.size || !std::isdigit(b.data[at])) {
            return std::nullopt;
        }
        v = 0;
        while (at < b.size && std::isdigit(b.data[at])) {
            v = v * 10 + (b.data[at++] - '0');
            if (v > 1000000000) {
                break;  // far beyond any limit: no need to read on
            }
        }
    }
    return Size{values[0], values[1]};
}

}  // namespace

ImageHeader readImageHeader(const unsigned char* data, std::size_t size, const std::string& source,
                            std::int64_t max_pixels) {
    const Bytes b{data, size};
    const auto starts = [&](std::initializer_list<unsigned> magic) {
        std::size_t i = 0;
        for (const unsigned m : magic) {
            if (i >= size || data[i] != m) {
                return false;
            }
            ++i;
        }
        return true;
    };
    ImageHeader h;
    std::optional<Size> s;
    bool png = false;
    if (starts({0x89, 'P', 'N', 'G', 0x0D, 0x0A, 0x1A, 0x0A})) {
        h.format = "PNG";
        s = pngSize(b);
        png = true;
    } else if (starts({0xFF, 0xD8})) {
        h.format = "JPEG";
        s = jpegSize(b);
    } else if (starts({'B', 'M'})) {
        h.format = "BMP";
        s = bmpSize(b);
    } else if (starts({'I', 'I', 42, 0}) || starts({'M', 'M', 0, 42})) {
        h.format = "TIFF";
        s = tiffSize(b);
    } else if (size >= 2 && data[0] == 'P' && data[1] >= '1' && data[1] <= '6') {
        h.format = "PNM";
        s = pnmSize(b);
    } else {
        throw ImageFileError(source +
                             ": not an image the project reads (expected PNG, JPEG, BMP, TIFF or "
                             "PNM, found by its first bytes)");
    }
    if (!s) {
        throw ImageFileError(source + ": a truncated or corrupt " + h.format +
                             " header (no image size found)");
    }
    const std::string claimed = std::to_string(s->width) + "x" + std::to_string(s->height);
    if (s->width < 1 || s->height < 1 || s->width > kMaxImageSidePx ||
        s->height > kMaxImageSidePx || s->width * s->height > max_pixels) {
        throw ImageFileError(source + ": the " + h.format + " header claims " + claimed +
                             " pixels; expected 1 to " + std::to_string(kMaxImageSidePx) +
                             " a side and at most " + std::to_string(max_pixels / 1000000) +
                             " megapixels");
    }
    if (png) {
        if (const std::string problem = pngChunkProblem(b); !problem.empty()) {
            throw ImageFileError(source + ": a PNG that lies about its chunks: " + problem);
        }
    }
    h.width = static_cast<int>(s->width);
    h.height = static_cast<int>(s->height);
    return h;
}

cv::Mat decodeImage(const unsigned char* data, std::size_t size, int flags,
                    const std::string& source, std::int64_t max_pixels) {
    const ImageHeader h = readImageHeader(data, size, source, max_pixels);
    cv::Mat image;
    try {
        const cv::Mat raw(1, static_cast<int>(size), CV_8UC1, const_cast<unsigned char*>(data));
        image = cv::imdecode(raw, flags);
    } catch (const cv::Exception& e) {
        throw ImageFileError(source + ": the " + h.format + " image does not decode (" + e.msg +
                             ")");
    }
    if (image.empty()) {
        throw ImageFileError(source + ": the " + h.format + " image does not decode (corrupt?)");
    }
    return image;
}

cv::Mat loadImageFile(const std::string& path, int flags, std::int64_t max_pixels) {
    std::string bytes;
    try {
        bytes = readInputFile(path, kImageFile);
    } catch (const InputFileError& e) {
        throw ImageFileError(e.what());
    }
    return decodeImage(reinterpret_cast<const unsigned char*>(bytes.data()), bytes.size(), flags,
                       path, max_pixels);
}

}  // namespace needlesteer::vision
