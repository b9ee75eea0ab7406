#include "imaging/SideViewRenderer.hpp"

#include "caseDict/Error.hpp"
#include "frames/FrameFile.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace gf
{

namespace
{

constexpr int tileSize = 32;   // px; (32*s)^2 floats per buffer stay in L2 for s <= 4

std::uint64_t nameKey(const std::string& name)
{
    std::uint64_t h = 1469598103934665603ULL;   // FNV-1a
    for (unsigned char c : name)
    {
        h = (h ^ c)*1099511628211ULL;
    }
    return h;
}

//- One row of sub-samples of one disc: z-test and Lambert shading,
//  value = base + max(0, kx*dx + kz + kh*h) with h the sphere height at dx.
//  SSE2 four at a time (the compiler will not vectorise it without
//  -ffast-math because of sqrt and min/max semantics), the same arithmetic
//  in the scalar tail.
void spanLambert
(
    float* depths, float* values, int count, float dx0, float stepX, float w2,
    float centreDepth, float base, float kx, float kz, float kh
)
{
    const float infinity = std::numeric_limits<float>::infinity();
    int i = 0;
#if defined(__SSE2__)
    const __m128 vW2 = _mm_set1_ps(w2), vCentre = _mm_set1_ps(centreDepth);
    const __m128 vBase = _mm_set1_ps(base), vKx = _mm_set1_ps(kx), vKz = _mm_set1_ps(kz);
    const __m128 vKh = _mm_set1_ps(kh), vZero = _mm_setzero_ps(), vInf = _mm_set1_ps(infinity);
    const __m128 vDx0 = _mm_set1_ps(dx0), vStep = _mm_set1_ps(stepX);
    const __m128 lanes = _mm_setr_ps(0.0f, 1.0f, 2.0f, 3.0f);
    for (; i + 4 <= count; i += 4)
    {
        const __m128 index = _mm_add_ps(_mm_set1_ps(static_cast<float>(i)), lanes);
        const __m128 dx = _mm_add_ps(vDx0, _mm_mul_ps(index, vStep));
        const __m128 h2 = _mm_sub_ps(vW2, _mm_mul_ps(dx, dx));
        const __m128 h = _mm_sqrt_ps(_mm_max_ps(h2, vZero));
        const __m128 inside = _mm_cmpgt_ps(h2, vZero);
        const __m128 depth = _mm_or_ps(_mm_and_ps(inside, _mm_sub_ps(vCentre, h)),
                                       _mm_andnot_ps(inside, vInf));
        const __m128 previous = _mm_loadu_ps(depths + i);
        const __m128 take = _mm_cmplt_ps(depth, previous);
        const __m128 lambert = _mm_add_ps(_mm_add_ps(_mm_mul_ps(vKx, dx), vKz), _mm_mul_ps(vKh, h));
        const __m128 value = _mm_add_ps(vBase, _mm_max_ps(lambert, vZero));
        const __m128 old = _mm_loadu_ps(values + i);
        _mm_storeu_ps(values + i, _mm_or_ps(_mm_and_ps(take, value), _mm_andnot_ps(take, old)));
        _mm_storeu_ps(depths + i, _mm_or_ps(_mm_and_ps(take, depth), _mm_andnot_ps(take, previous)));
    }
#endif
    for (; i < count; ++i)
    {
        const float dx = dx0 + static_cast<float>(i)*stepX;
        const float h2 = w2 - dx*dx;
        if (!(h2 > 0.0f))
        {
            continue;
        }
        const float h = std::sqrt(h2);
        const float depth = centreDepth - h;
        if (depth < depths[i])
        {
            depths[i] = depth;
            const float lambert = kx*dx + kz + kh*h;
            values[i] = base + (lambert > 0.0f ? lambert : 0.0f);
        }
    }
}

//- As spanLambert, with the value multiplied by (1 + amplitude*pattern), the
//  pattern read bilinearly from the grain's map at (n_right, n_up)
void spanTextured
(
    float* depths, float* values, int count, float dx0, float stepX, float w2,
    float centreDepth, float base, float kx, float kz, float kh,
    const PatternMap& map, float invR, float up, float amplitude
)
{
    constexpr int n = PatternMap::size;
    const float half = 0.5f*(n - 1);
    const float v = std::min(std::max((up + 1.0f)*half, 0.0f), n - 1.0f);
    const int j = std::min(static_cast<int>(v), n - 2);
    const float fv = v - j;
    const float* row0 = map.values.data() + static_cast<std::size_t>(j)*n;
    const float* row1 = row0 + n;
    for (int i = 0; i < count; ++i)
    {
        const float dx = dx0 + static_cast<float>(i)*stepX;
        const float h2 = w2 - dx*dx;
        if (!(h2 > 0.0f))
        {
            continue;
        }
        const float h = std::sqrt(h2);
        const float depth = centreDepth - h;
        if (!(depth < depths[i]))
        {
            continue;
        }
        depths[i] = depth;
        const float u = std::min(std::max((dx*invR + 1.0f)*half, 0.0f), n - 1.0f);
        const int c = std::min(static_cast<int>(u), n - 2);
        const float fu = u - c;
        const float pattern = (row0[c] + (row0[c + 1] - row0[c])*fu)*(1.0f - fv)
                            + (row1[c] + (row1[c + 1] - row1[c])*fu)*fv;
        const float lambert = kx*dx + kz + kh*h;
        values[i] = (base + (lambert > 0.0f ? lambert : 0.0f))*(1.0f + amplitude*pattern);
    }
}

} // namespace


SideViewRenderer::SideViewRenderer(const RenderOptions& options)
:
    options_(options),
    texture_(options)
{}


void SideViewRenderer::collect
(
    const Frame& frame, const CameraView& view, double periodLength,
    double timeShift, std::vector<Disc>& discs
) const
{
    discs.clear();
    const double p = view.pixelSize;
    const double periodPx = periodLength > 0.0 ? periodLength/p : 0.0;
    // periodic x: wrap into [xlo, xlo + L) first (unwrapped coordinates are many periods out)
    const double xlo = frame.box[1] > frame.box[0] ? frame.box[0] : 0.0;
    const std::size_t n = frame.size();
    for (std::size_t i = 0; i < n; ++i)
    {
        const double y = frame.y[i] + timeShift*frame.vy[i];
        const double distance = view.distanceFromWall(y);
        // (written so that a NaN position or diameter is skipped, never drawn)
        if (!(distance <= view.depthOfField) || !std::isfinite(frame.x[i]) || !std::isfinite(frame.z[i])
            || !std::isfinite(frame.vx[i]) || !std::isfinite(frame.vz[i]))
        {
            continue;
        }
        Disc disc;
        disc.radiusMetres = 0.5*frame.d[i];
        disc.radius = disc.radiusMetres/p;
        if (!(disc.radius > 0.0) || !std::isfinite(disc.radius))
        {
            continue;
        }
        double x = frame.x[i] + timeShift*frame.vx[i];
        if (periodLength > 0.0)
        {
            x = xlo + (x - xlo) - periodLength*std::floor((x - xlo)/periodLength);
        }
        disc.column = view.column(x);
        disc.row = view.row(frame.z[i] + timeShift*frame.vz[i]);
        disc.depth = distance/p;
        disc.vx = frame.vx[i];
        disc.vz = frame.vz[i];
        disc.id = frame.id[i];
        disc.textureId = static_cast<std::uint64_t>(std::llround(std::max(0.0f, frame.id[i])));
        disc.albedo = static_cast<float>(texture_.albedo(disc.textureId));

        if (disc.row + disc.radius < -0.5 || disc.row - disc.radius > view.nz - 0.5)
        {
            continue;
        }
        const double baseColumn = disc.column;
        for (int k = -1; k <= 1; ++k)
        {
            if (k != 0 && periodPx <= 0.0)
            {
                continue;
            }
            disc.column = baseColumn + k*periodPx;
            if (disc.column + disc.radius >= -0.5 && disc.column - disc.radius <= view.nx - 0.5)
            {
                discs.push_back(disc);
            }
        }
    }
}


namespace
{

//- The pixels a disc touches, clipped to the image (empty when c0 > c1 or r0 > r1)
struct PixelBox
{
    int c0, c1, r0, r1;
};

//- The discs over each tile (indices into discs), tiles row by row
std::vector<std::vector<int>> binByTile(const std::vector<PixelBox>& boxes,
                                        int tilesX, int tilesZ)
{
    std::vector<std::vector<int>> bins(static_cast<std::size_t>(tilesX)*tilesZ);
    for (std::size_t d = 0; d < boxes.size(); ++d)
    {
        const PixelBox& b = boxes[d];
        if (b.c0 > b.c1 || b.r0 > b.r1)
        {
            continue;
        }
        for (int tz = b.r0/tileSize; tz <= b.r1/tileSize; ++tz)
        {
            for (int tx = b.c0/tileSize; tx <= b.c1/tileSize; ++tx)
            {
                bins[static_cast<std::size_t>(tz)*tilesX + tx].push_back(static_cast<int>(d));
            }
        }
    }
    return bins;
}

} // namespace


struct SideViewRenderer::Tile
{
    Tile(int s, bool truth)
    :
        s(s), subSide(tileSize*s),
        subDepth(static_cast<std::size_t>(subSide)*subSide), subValue(subDepth.size()),
        pixelDepth(truth ? static_cast<std::size_t>(tileSize)*tileSize : 0),
        pixelOwner(pixelDepth.size())
    {}

    //- Start tile (tx, tz) of an nx x nz image
    void reset(int tx, int tz, int nx, int nz, float background)
    {
        pc0 = tx*tileSize;
        pr0 = tz*tileSize;
        tileW = std::min(nx, pc0 + tileSize) - pc0;
        tileH = std::min(nz, pr0 + tileSize) - pr0;
        const float infinity = std::numeric_limits<float>::infinity();
        std::fill(subDepth.begin(), subDepth.end(), infinity);
        std::fill(subValue.begin(), subValue.end(), background);
        std::fill(pixelDepth.begin(), pixelDepth.end(), infinity);
        std::fill(pixelOwner.begin(), pixelOwner.end(), -1);
    }

    //- Each pixel the mean of its s x s sub-samples, added to `accumulate`
    void resolve(cv::Mat1f& accumulate) const
    {
        const float norm = 1.0f/(s*s);
        for (int pr = 0; pr < tileH; ++pr)
        {
            for (int pc = 0; pc < tileW; ++pc)
            {
                float sum = 0.0f;
                for (int j = 0; j < s; ++j)
                {
                    const float* row = subValue.data() + static_cast<std::size_t>(pr*s + j)*subSide + pc*s;
                    for (int i = 0; i < s; ++i)
                    {
                        sum += row[i];
                    }
                }
                accumulate(pr0 + pr, pc0 + pc) += sum*norm;
            }
        }
    }

    const int s, subSide;
    int pc0 = 0, pr0 = 0, tileW = 0, tileH = 0;
    std::vector<float> subDepth, subValue;
    std::vector<float> pixelDepth;      //!< truth: the nearest disc's depth per pixel
    std::vector<int> pixelOwner;        //!< truth: that disc (-1: none)
};


void SideViewRenderer::drawTiles
(
    const std::vector<Disc>& discs, const CameraView& view,
    cv::Mat1f& accumulate, SideViewImage* truth
) const
{
    const int nx = view.nx, nz = view.nz;
    const int tilesX = (nx + tileSize - 1)/tileSize;
    const int tilesZ = (nz + tileSize - 1)/tileSize;
    std::vector<PixelBox> boxes(discs.size());
    for (std::size_t d = 0; d < discs.size(); ++d)
    {
        const Disc& disc = discs[d];
        boxes[d] = {std::max(0, static_cast<int>(std::floor(disc.column - disc.radius + 0.5))),
                    std::min(nx - 1, static_cast<int>(std::floor(disc.column + disc.radius + 0.5))),
                    std::max(0, static_cast<int>(std::floor(disc.row - disc.radius + 0.5))),
                    std::min(nz - 1, static_cast<int>(std::floor(disc.row + disc.radius + 0.5)))};
    }
    const std::vector<std::vector<int>> bins = binByTile(boxes, tilesX, tilesZ);
    const float background = static_cast<float>(options_.background);
    Tile tile(options_.supersampling, truth != nullptr);
    for (int tz = 0; tz < tilesZ; ++tz)
    {
        for (int tx = 0; tx < tilesX; ++tx)
        {
            const auto& bin = bins[static_cast<std::size_t>(tz)*tilesX + tx];
            if (bin.empty())
            {
                const int pc0 = tx*tileSize, pr0 = tz*tileSize;
                for (int r = pr0; r < std::min(nz, pr0 + tileSize); ++r)
                    for (int c = pc0; c < std::min(nx, pc0 + tileSize); ++c)
                        accumulate(r, c) += background;
                continue;
            }
            tile.reset(tx, tz, nx, nz, background);
            for (int d : bin)
            {
                drawDisc(discs[d], tile);
                if (truth) markOwner(discs[d], d, tile);
            }
            tile.resolve(accumulate);
            if (truth) writeTruth(tile, discs, nx, *truth);
        }
    }
}


void SideViewRenderer::drawDisc(const Disc& disc, Tile& tile) const
{
    const int s = tile.s;
    const double invS = 1.0/s;
    const double ambient = options_.ambient, diffuse = options_.diffuse;
    const auto& light = options_.lightDirection;
    const bool flat = options_.shading == RenderOptions::Shading::flat;
    const bool textured = options_.textureAmplitude > 0.0;
    const double r = disc.radius, r2 = r*r, invR = 1.0/r;
    const std::shared_ptr<const PatternMap> pattern
        = textured ? texture_.patternMap(disc.textureId, disc.radiusMetres) : nullptr;
    const double localCol = disc.column - tile.pc0, localRow = disc.row - tile.pr0;
    // Sub-sample (i, j) of the tile sits at pixel coordinate pc0 + (i + 0.5)/s - 0.5
    const int si1 = tile.tileW*s, sj1 = tile.tileH*s;
    const int j0 = std::max(0, static_cast<int>(std::ceil((localRow - r + 0.5)*s - 0.5)));
    const int j1 = std::min(sj1 - 1, static_cast<int>(std::floor((localRow + r + 0.5)*s - 0.5)));
    for (int j = j0; j <= j1; ++j)
    {
        const double dz = (j + 0.5)*invS - 0.5 - localRow;
        const double w2 = r2 - dz*dz;
        if (w2 <= 0.0)
        {
            continue;
        }
        const double w = std::sqrt(w2);
        const int i0 = std::max(0, static_cast<int>(std::ceil((localCol - w + 0.5)*s - 0.5)));
        const int i1 = std::min(si1 - 1, static_cast<int>(std::floor((localCol + w + 0.5)*s - 0.5)));
        float* depthRow = tile.subDepth.data() + static_cast<std::size_t>(j)*tile.subSide;
        float* valueRow = tile.subValue.data() + static_cast<std::size_t>(j)*tile.subSide;
        // value = albedo*(ambient + diffuse*max(0, n.L)), n = (dx, -dz, h)/r
        const float k = flat ? 0.0f : static_cast<float>(disc.albedo*diffuse*invR);
        const float base = static_cast<float>(disc.albedo*(flat ? ambient + diffuse : ambient));
        const float kx = k*static_cast<float>(light[0]);
        const float kz = k*static_cast<float>(-dz*light[1]);
        const float kh = k*static_cast<float>(light[2]);
        if (textured)
        {
            spanTextured(depthRow + i0, valueRow + i0, i1 - i0 + 1,
                         static_cast<float>((i0 + 0.5)*invS - 0.5 - localCol),
                         static_cast<float>(invS), static_cast<float>(w2),
                         static_cast<float>(disc.depth), base, kx, kz, kh,
                         *pattern, static_cast<float>(invR), static_cast<float>(-dz*invR),
                         static_cast<float>(options_.textureAmplitude));
            continue;
        }
        spanLambert(depthRow + i0, valueRow + i0, i1 - i0 + 1,
                    static_cast<float>((i0 + 0.5)*invS - 0.5 - localCol),
                    static_cast<float>(invS), static_cast<float>(w2),
                    static_cast<float>(disc.depth), base, kx, kz, kh);
    }
}


void SideViewRenderer::markOwner(const Disc& disc, int d, Tile& tile)
{
    const double r = disc.radius, r2 = r*r;
    const double localCol = disc.column - tile.pc0, localRow = disc.row - tile.pr0;
    const int r0 = std::max(0, static_cast<int>(std::ceil(localRow - r)));
    const int r1 = std::min(tile.tileH - 1, static_cast<int>(std::floor(localRow + r)));
    for (int pr = r0; pr <= r1; ++pr)
    {
        const double dz = pr - localRow;
        const double w2 = r2 - dz*dz;
        if (w2 <= 0.0)
        {
            continue;
        }
        const double w = std::sqrt(w2);
        const int c0 = std::max(0, static_cast<int>(std::ceil(localCol - w)));
        const int c1 = std::min(tile.tileW - 1, static_cast<int>(std::floor(localCol + w)));
        for (int pc = c0; pc <= c1; ++pc)
        {
            const double dx = pc - localCol;
            const double h2 = w2 - dx*dx;
            if (h2 <= 0.0)
            {
                continue;
            }
            const float depth = static_cast<float>(disc.depth - std::sqrt(h2));
            const std::size_t k = static_cast<std::size_t>(pr)*tileSize + pc;
            if (depth < tile.pixelDepth[k])
            {
                tile.pixelDepth[k] = depth;
                tile.pixelOwner[k] = d;
            }
        }
    }
}


void SideViewRenderer::writeTruth(const Tile& tile, const std::vector<Disc>& discs, int nx,
                                  SideViewImage& truth)
{
    for (int pr = 0; pr < tile.tileH; ++pr)
    {
        for (int pc = 0; pc < tile.tileW; ++pc)
        {
            const int owner = tile.pixelOwner[static_cast<std::size_t>(pr)*tileSize + pc];
            if (owner < 0)
            {
                continue;
            }
            const std::size_t k = static_cast<std::size_t>(tile.pr0 + pr)*nx + tile.pc0 + pc;
            truth.truthVx[k] = discs[owner].vx;
            truth.truthVz[k] = discs[owner].vz;
            truth.truthId[k] = discs[owner].id;
        }
    }
}


SideViewImage SideViewRenderer::render
(
    const Frame& frame, const CameraView& view, double periodLength,
    std::uint64_t imageIndex, bool truth
) const
{
    if (view.nx <= 0 || view.nz <= 0 || !(view.pixelSize > 0.0))
    {
        throw Error("view '" + view.name + "' has an empty pixel grid ("
                    + std::to_string(view.nx) + " x " + std::to_string(view.nz) + " px)");
    }
    SideViewImage image;
    image.intensity = cv::Mat1f(view.nz, view.nx, 0.0f);
    if (truth)
    {
        const std::size_t n = static_cast<std::size_t>(view.nx)*view.nz;
        const float nan = std::numeric_limits<float>::quiet_NaN();
        image.hasTruth = true;
        image.truthVx.assign(n, nan);
        image.truthVz.assign(n, nan);
        image.truthId.assign(n, -1.0f);
    }

    const bool blurred = options_.exposureTime > 0.0 && options_.exposureSamples > 1;
    const int samples = blurred ? options_.exposureSamples : 1;
    std::vector<Disc> discs;
    for (int k = 0; k < samples; ++k)
    {
        const double shift = blurred ? options_.exposureTime*((k + 0.5)/samples - 0.5) : 0.0;
        collect(frame, view, periodLength, shift, discs);
        // truth (which grain is seen where) from the sub-exposure nearest mid-exposure
        const bool truthHere = truth && (!blurred || k == samples/2);
        if (k == 0 || truthHere)
        {
            image.drawn = 0;
            for (const Disc& d : discs)
            {
                // count each grain once, not its periodic copies
                image.drawn += (d.column >= -0.5 && d.column < view.nx - 0.5) ? 1 : 0;
            }
        }
        drawTiles(discs, view, image.intensity, truthHere ? &image : nullptr);
    }
    if (samples > 1)
    {
        image.intensity *= 1.0/samples;
    }

    if (options_.noiseSigma > 0.0)
    {
        const std::uint64_t key = GrainTexture::hash(GrainTexture::hash(options_.noiseSeed)
                                                     ^ nameKey(view.name))
                                ^ GrainTexture::hash(imageIndex + 0x7f4a7c15ULL);
        const float sigma = static_cast<float>(options_.noiseSigma);
        for (int r = 0; r < view.nz; ++r)
        {
            float* row = image.intensity.ptr<float>(r);
            for (int c = 0; c < view.nx; ++c)
            {
                const std::uint64_t pixel = static_cast<std::uint64_t>(r)*view.nx + c;
                row[c] += sigma*static_cast<float>(GrainTexture::normalFromKey(key ^ (pixel*0x9e3779b97f4a7c15ULL)));
            }
        }
    }
    return image;
}


cv::Mat SideViewRenderer::quantise(const cv::Mat1f& intensity, int bits)
{
    cv::Mat out;
    if (bits == 8)
    {
        intensity.convertTo(out, CV_8U, 255.0);      // saturating, rounds to nearest
    }
    else if (bits == 16)
    {
        intensity.convertTo(out, CV_16U, 65535.0);
    }
    else
    {
        throw Error("image bit depth must be 8 or 16, not " + std::to_string(bits));
    }
    return out;
}

} // namespace gf
