// Reshaper: the budget plan, the two decode passes (in memory, or scattered into a band file) and
// the cache-friendly band transpose that both paths share.
#include "preprocess/reshaper.h"

#include "btfcut/cli/progress.h"
#include "btfcut/cli/report.h"
#include "btfcut/errors.h"
#include "btfcut/formats/temp_btf.h"
#include "btfcut/log.h"
#include "btfcut/util/memory.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <exception>
#include <filesystem>
#include <functional>
#include <future>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

namespace btf::preprocess {
namespace {

namespace fs = std::filesystem;

constexpr std::uint64_t kMiB = std::uint64_t{1} << 20;
// Texel records per hand-over to the writer: large enough to amortise the call, small enough to
// stay in cache while the transpose fills it.
constexpr std::uint64_t kChunkBytes = 4 * kMiB;
// Texels transposed together: each image contributes 1.5 KiB in a row (8-bit RGB), while the
// lines of their records stay cached across images. 512 was fastest of 32..2048 on the benchmark.
constexpr std::uint64_t kTileTexels = 512;

std::string Bytes(std::uint64_t bytes) {
  if (bytes >= (std::uint64_t{1} << 30)) return fmt::format("{:.2f} GiB", static_cast<double>(bytes) / (1 << 30));
  if (bytes >= kMiB) return fmt::format("{:.1f} MiB", static_cast<double>(bytes) / kMiB);
  return fmt::format("{} bytes", bytes);
}

// A scratch file that is unlinked as soon as it is opened: it disappears when closed, also when
// the process is killed.
class ScratchFile {
 public:
  ScratchFile(const std::string& dir, std::uint64_t size) {
    std::error_code ec;
    fs::create_directories(dir, ec);
    static std::atomic<unsigned> counter{0};
    path_ = (fs::path(dir) / fmt::format("preprocess-{}-{}.bands", getpid(), counter++)).string();
    fd_ = ::open(path_.c_str(), O_RDWR | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
    if (fd_ < 0) ThrowErrno(path_, "cannot create the scratch file");
    ::unlink(path_.c_str());
    struct statvfs fsStats {};
    if (::statvfs(dir.c_str(), &fsStats) == 0) {
      const std::uint64_t free = std::uint64_t{fsStats.f_bavail} * fsStats.f_frsize;
      if (free < size) {
        ::close(fd_);
        throw IoError(path_, fmt::format("the scratch file needs {}, only {} are free there (set "
                                         "scratchDir or a larger memoryBudget)",
                                         Bytes(size), Bytes(free)));
      }
    }
    // Reserve the space now, so that a full disk fails before hours of decoding.
    if (const int rc = ::posix_fallocate(fd_, 0, static_cast<off_t>(size)); rc == ENOSPC) {
      ::close(fd_);
      throw IoError(path_, "no space left for the scratch file");
    }
  }
  ~ScratchFile() { ::close(fd_); }
  ScratchFile(const ScratchFile&) = delete;
  ScratchFile& operator=(const ScratchFile&) = delete;

  void WriteAt(std::uint64_t offset, const std::byte* data, std::uint64_t size) const {
    while (size > 0) {
      const ssize_t n = ::pwrite(fd_, data, size, static_cast<off_t>(offset));
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) ThrowErrno(path_, "cannot write the scratch file");
      data += n;
      offset += static_cast<std::uint64_t>(n);
      size -= static_cast<std::uint64_t>(n);
    }
  }
  void ReadAt(std::uint64_t offset, std::byte* data, std::uint64_t size) const {
    while (size > 0) {
      const ssize_t n = ::pread(fd_, data, size, static_cast<off_t>(offset));
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) ThrowErrno(path_, "cannot read the scratch file");
      data += n;
      offset += static_cast<std::uint64_t>(n);
      size -= static_cast<std::uint64_t>(n);
    }
  }
  const std::string& Path() const { return path_; }

 private:
  std::string path_;
  int fd_ = -1;
};

// A large anonymous mapping with transparent huge pages requested: the transpose touches a page
// of every image per tile, and 4 KiB pages would make it TLB-bound. Pages are mapped on first
// touch, so the buffer costs memory only as it fills.
class LargeBuffer {
 public:
  explicit LargeBuffer(std::uint64_t size) : size_(std::max<std::uint64_t>(size, 1)) {
    void* p = ::mmap(nullptr, size_, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (p == MAP_FAILED) throw Error(fmt::format("cannot allocate {} for the reshape buffer", Bytes(size_)));
    ::madvise(p, size_, MADV_HUGEPAGE);  // advice only; fine where unsupported
    data_ = static_cast<std::byte*>(p);
  }
  ~LargeBuffer() { ::munmap(data_, size_); }
  LargeBuffer(const LargeBuffer&) = delete;
  LargeBuffer& operator=(const LargeBuffer&) = delete;
  std::byte* Data() const { return data_; }

 private:
  std::uint64_t size_;
  std::byte* data_ = nullptr;
};

// Runs `work(image, thread)` for every image on `threads` threads, each image once. The first
// exception stops the others from starting new images and is rethrown here.
void ForEachImage(std::uint64_t images, unsigned threads, const std::function<void(std::uint64_t, unsigned)>& work) {
  std::atomic<std::uint64_t> next{0};
  std::atomic<bool> failed{false};
  std::exception_ptr error;
  std::mutex errorMutex;
  const auto body = [&](unsigned thread) {
    for (;;) {
      if (failed.load()) return;
      const std::uint64_t image = next.fetch_add(1);
      if (image >= images) return;
      try {
        work(image, thread);
      } catch (...) {
        std::lock_guard lock(errorMutex);
        if (!error) error = std::current_exception();
        failed = true;
        return;
      }
    }
  };
  std::vector<std::jthread> pool;
  for (unsigned t = 1; t < threads; ++t) pool.emplace_back(body, t);
  body(0);
  pool.clear();  // joins
  if (error) std::rethrow_exception(error);
}

// Records [first, first + count) of a band into `out`. The band is image-major: image i holds
// `bandTexels` pixels of `PixelBytes` bytes each. Tiles keep the destination lines in cache while
// every image adds its pixel to them.
template <std::size_t PixelBytes>
void TransposeTiles(const std::byte* band, std::uint64_t bandTexels, std::uint64_t images, std::uint64_t first,
                    std::uint64_t count, std::size_t pixelBytes, std::byte* out) {
  const std::size_t size = PixelBytes != 0 ? PixelBytes : pixelBytes;
  const std::uint64_t recordBytes = images * size;
  for (std::uint64_t tile = 0; tile < count; tile += kTileTexels) {
    const std::uint64_t tileCount = std::min(kTileTexels, count - tile);
    for (std::uint64_t image = 0; image < images; ++image) {
      const std::byte* src = band + (image * bandTexels + first + tile) * size;
      std::byte* dst = out + tile * recordBytes + image * size;
      for (std::uint64_t p = 0; p < tileCount; ++p) {
        std::memcpy(dst + p * recordBytes, src + p * size, size);  // fixed size: inlined
      }
    }
  }
}

void Transpose(const std::byte* band, std::uint64_t bandTexels, std::uint64_t images, std::uint64_t first,
               std::uint64_t count, std::size_t pixelBytes, std::byte* out) {
  switch (pixelBytes) {
    case 1:
      return TransposeTiles<1>(band, bandTexels, images, first, count, pixelBytes, out);
    case 2:
      return TransposeTiles<2>(band, bandTexels, images, first, count, pixelBytes, out);
    case 3:
      return TransposeTiles<3>(band, bandTexels, images, first, count, pixelBytes, out);
    case 4:
      return TransposeTiles<4>(band, bandTexels, images, first, count, pixelBytes, out);
    case 6:
      return TransposeTiles<6>(band, bandTexels, images, first, count, pixelBytes, out);
    case 12:
      return TransposeTiles<12>(band, bandTexels, images, first, count, pixelBytes, out);
    default:
      return TransposeTiles<0>(band, bandTexels, images, first, count, pixelBytes, out);
  }
}

// Appends every record of one band (rows [y0, y0 + rows)) to the writer. Chunks are transposed
// by `threads` threads (disjoint tiles) into one of two buffers while the previous chunk is being
// checksummed and written, so that the write overlaps the next transpose.
void EmitBand(const std::byte* band, const ImageGeometry& geometry, std::uint32_t rows, std::uint64_t chunkTexels,
              unsigned threads, std::byte* const (&chunks)[2], format::TempBtfWriter& writer, cli::Progress& progress) {
  const std::uint64_t bandTexels = std::uint64_t{rows} * geometry.width;
  const std::uint64_t recordBytes = geometry.TexelRecordBytes();
  std::future<void> pending;  // the append of the previous chunk
  std::uint64_t k = 0;
  for (std::uint64_t first = 0; first < bandTexels; first += chunkTexels, ++k) {
    const std::uint64_t count = std::min(chunkTexels, bandTexels - first);
    std::byte* out = chunks[k % 2];
    // Split at tile boundaries, so that every thread keeps whole tiles.
    const std::uint64_t tiles = (count + kTileTexels - 1) / kTileTexels;
    const unsigned helpers = static_cast<unsigned>(std::min<std::uint64_t>(threads, tiles));
    const auto part = [&](unsigned t) {
      const std::uint64_t t0 = tiles * t / helpers * kTileTexels;
      const std::uint64_t t1 = std::min(count, tiles * (t + 1) / helpers * kTileTexels);
      if (t1 > t0) {
        Transpose(band, bandTexels, geometry.imageCount, first + t0, t1 - t0, geometry.PixelBytes(),
                  out + t0 * recordBytes);
      }
    };
    {
      std::vector<std::jthread> pool;
      for (unsigned t = 1; t < helpers; ++t) pool.emplace_back(part, t);
      part(0);
    }
    if (pending.valid()) pending.get();  // rethrows a failed write
    pending = std::async(std::launch::async, [&writer, &progress, out, count, recordBytes] {
      writer.AppendRaw(std::span(out, count * recordBytes));
      progress.Advance(count);
    });
  }
  if (pending.valid()) pending.get();
}

double Since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

ReshapePlan PlanReshape(const ImageGeometry& geometry, std::uint64_t decodeScratchBytes, const ReshapeOptions& options,
                        std::uint64_t processBytes) {
  BTF_CHECK(geometry.imageCount > 0 && geometry.width > 0 && geometry.height > 0);
  ReshapePlan plan;
  const std::uint64_t budget = options.memoryBudget;
  const unsigned threads = std::max(1u, options.decodeThreads);
  // The program, the image decoders' own state and the writer's block buffers live outside our
  // buffers: what the process holds now plus 16 MiB for blocks, stacks and decoders, or (not
  // counting the process) an eighth of the budget, at most 64 MiB.
  plan.reservedBytes = options.countProcessMemory ? processBytes + 16 * kMiB : std::min(64 * kMiB, budget / 8);
  if (plan.reservedBytes >= budget) {
    throw Error(fmt::format("memoryBudget {} is below what the process itself needs ({} resident + 16 MiB)",
                            Bytes(budget), Bytes(processBytes)));
  }
  const std::uint64_t available = budget - plan.reservedBytes;
  const std::uint64_t recordBytes = geometry.TexelRecordBytes();
  const std::uint64_t texels = std::uint64_t{geometry.width} * geometry.height;
  plan.chunkTexels = std::clamp<std::uint64_t>(std::min(kChunkBytes, available / 16) / recordBytes, 1, texels);
  const std::uint64_t chunkBytes = 2 * plan.chunkTexels * recordBytes;  // double-buffered

  const std::uint64_t inMemoryBytes = geometry.TotalBytes() + chunkBytes + threads * decodeScratchBytes;
  if (inMemoryBytes <= available) {
    plan.inMemory = true;
    plan.bands = 1;
    plan.rowsPerBand = geometry.height;
    plan.bandBytes = geometry.TotalBytes();
    plan.plannedBytes = inMemoryBytes;
    return plan;
  }

  // Out of core: one band, the chunk and a decoded image (plus scratch) per thread at once.
  const std::uint64_t fixed = chunkBytes + threads * (geometry.ImageBytes() + decodeScratchBytes);
  const std::uint64_t bandRowBytes = geometry.RowBytes() * geometry.imageCount;
  const std::uint64_t rows = available > fixed ? (available - fixed) / bandRowBytes : 0;
  if (rows == 0) {
    throw Error(fmt::format(
        "memoryBudget {} is too small for this material: one row of every image ({}), one "
        "decoded image per thread and the output chunk ({}) need {}, besides the {} kept for the "
        "process itself",
        Bytes(budget), Bytes(bandRowBytes), Bytes(fixed), Bytes(fixed + bandRowBytes), Bytes(plan.reservedBytes)));
  }
  plan.inMemory = false;
  plan.bands = static_cast<std::uint32_t>((geometry.height + rows - 1) / rows);
  // Even bands: the same number of passes, less imbalance in the last one.
  plan.rowsPerBand = (geometry.height + plan.bands - 1) / plan.bands;
  plan.bandBytes = plan.rowsPerBand * bandRowBytes;
  plan.plannedBytes = plan.bandBytes + fixed;
  return plan;
}

ReshapeStats Reshape(const RawBtfReader& reader, format::TempBtfWriter& writer, const ReshapeOptions& options,
                     cli::Report* report) {
  const ImageGeometry& geometry = reader.Geometry();
  BTF_CHECK_EQ(writer.Header().TexelBytes(), geometry.TexelRecordBytes());
  BTF_CHECK_EQ(writer.Header().material.TexelCount(), std::uint64_t{geometry.width} * geometry.height);
  const unsigned threads = std::max(1u, options.decodeThreads);

  ReshapeStats stats;
  stats.plan = PlanReshape(geometry, reader.DecodeScratchBytes(), options,
                           options.countProcessMemory ? util::CurrentRssBytes() : 0);
  const ReshapePlan& plan = stats.plan;
  log::Info("memory budget {}: {} ({} band{} of {} rows, {} each), {} decode thread{}", Bytes(options.memoryBudget),
            plan.inMemory ? "in memory" : "out of core", plan.bands, plan.bands == 1 ? "" : "s", plan.rowsPerBand,
            Bytes(plan.bandBytes), threads, threads == 1 ? "" : "s");

  // Two chunk buffers: one is transposed into while the other is written.
  const LargeBuffer chunkBuffer(2 * plan.chunkTexels * geometry.TexelRecordBytes());
  std::byte* const chunks[2] = {chunkBuffer.Data(),
                                chunkBuffer.Data() + plan.chunkTexels * geometry.TexelRecordBytes()};
  const std::uint64_t imageBytes = geometry.ImageBytes();
  const std::uint64_t texels = std::uint64_t{geometry.width} * geometry.height;

  std::unique_ptr<LargeBuffer> band;
  std::unique_ptr<ScratchFile> scratch;
  {
    const auto start = std::chrono::steady_clock::now();
    cli::Progress progress("decoding", geometry.imageCount, "images");
    if (plan.inMemory) {
      // Each image lands directly in its slot of the image-major buffer: no copy.
      band = std::make_unique<LargeBuffer>(geometry.TotalBytes());
      ForEachImage(geometry.imageCount, threads, [&](std::uint64_t image, unsigned) {
        reader.Decode(image, std::span(band->Data() + image * imageBytes, imageBytes));
        progress.Advance();
      });
    } else {
      scratch = std::make_unique<ScratchFile>(options.scratchDir, geometry.TotalBytes());
      log::Debug("scratch file {} ({}), unlinked while open", scratch->Path(), Bytes(geometry.TotalBytes()));
      std::vector<std::vector<std::byte>> decoded(threads, std::vector<std::byte>(imageBytes));
      const std::uint64_t rowBytes = geometry.RowBytes();
      ForEachImage(geometry.imageCount, threads, [&](std::uint64_t image, unsigned thread) {
        std::vector<std::byte>& pixels = decoded[thread];
        reader.Decode(image, pixels);
        // Band b starts after the rows of every earlier band of every image; inside it, images
        // follow each other, so that pass 2 reads one band with one contiguous read.
        for (std::uint32_t b = 0; b < plan.bands; ++b) {
          const std::uint32_t y0 = b * plan.rowsPerBand;
          const std::uint32_t rows = std::min(plan.rowsPerBand, geometry.height - y0);
          const std::uint64_t bandStart = std::uint64_t{y0} * rowBytes * geometry.imageCount;
          scratch->WriteAt(bandStart + image * rows * rowBytes, pixels.data() + y0 * rowBytes, rows * rowBytes);
        }
        progress.Advance();
      });
      stats.scratchBytes = geometry.TotalBytes();
    }
    progress.Finish();
    stats.decodeSeconds = Since(start);
    if (report) report->AddPhaseSeconds("decode", stats.decodeSeconds);
  }
  log::Info("decoded {} images in {:.2f} s: {:.0f} images/s", geometry.imageCount, stats.decodeSeconds,
            static_cast<double>(geometry.imageCount) / std::max(stats.decodeSeconds, 1e-9));

  {
    const auto start = std::chrono::steady_clock::now();
    cli::Progress progress("reshaping", texels, "texels");
    if (plan.inMemory) {
      EmitBand(band->Data(), geometry, geometry.height, plan.chunkTexels, threads, chunks, writer, progress);
    } else {
      band = std::make_unique<LargeBuffer>(plan.bandBytes);
      const std::uint64_t bandRowBytes = geometry.RowBytes() * geometry.imageCount;
      for (std::uint32_t b = 0; b < plan.bands; ++b) {
        const std::uint32_t y0 = b * plan.rowsPerBand;
        const std::uint32_t rows = std::min(plan.rowsPerBand, geometry.height - y0);
        scratch->ReadAt(std::uint64_t{y0} * bandRowBytes, band->Data(), rows * bandRowBytes);
        EmitBand(band->Data(), geometry, rows, plan.chunkTexels, threads, chunks, writer, progress);
      }
    }
    progress.Finish();
    stats.transposeSeconds = Since(start);
    if (report) report->AddPhaseSeconds("reshape", stats.transposeSeconds);
  }
  return stats;
}

}  // namespace btf::preprocess
