/*---------------------------------------------------------------------------*\
Description
    gf::LabFootage: what a high-speed camera through a flume's side wall adds
    to an ideal image of the wall plane, so that clean synthetic frames (a DEM
    render, with its truth) become lab-like footage with a known answer
    (issue 19; docs/labFootage.md):
      - a barrel lens (gf::LensCalibration: pinhole + radial-tangential
        distortion), applied exactly: each camera pixel is traced back to the
        ideal image through the inverse distortion (as chessboardViews does
        for the board, so a calibration on those boards undoes it);
      - uneven light: a gain falling linearly across the image and a
        vignetting towards the corners;
      - flicker: the lamps' gain oscillating at flickerFrequency (mains light
        at 100 Hz, 18 frames per period at 1800 Hz);
      - a smeared free surface: a glow above the grains, decaying upwards
        over hazeLength pixels (scattered light, saltating dust);
      - sensor noise: read noise plus shot noise (σ ∝ √signal);
      - `bits` of data (12 for most high-speed cameras), values 0 … 2^bits − 1.
    The static substrate (a fixed rough bed, or the erodible bed below the
    flow) is in the clean frames already. Deterministic: a frame's noise
    depends on the seed and its index only.

Usage
    gf::LabFootage lab(settings, cv::Size(219, 510));
    cv::Mat frame = lab.frame(clean, index, time);   // CV_32F in [0, 1], quantised to bits
    cv::Mat tiff = lab.counts(frame);                // CV_16U, 0 … 2^bits − 1
\*---------------------------------------------------------------------------*/
#pragma once

#include "footage/LensCalibration.hpp"

#include <opencv2/core.hpp>

#include <vector>

namespace gf
{

struct LabFootageSettings
{
    LensCalibration lens;              //!< imageSize, camera and distortion set
    double lightGradient = 0.3;        //!< gain falls by this from the left to the right edge
    double vignetting = 0.2;           //!< gain falls by this at the corners
    double flicker = 0.08;             //!< relative amplitude of the light's oscillation
    double flickerFrequency = 100.0;   //!< Hz
    double haze = 0.04;                //!< glow just above the free surface, fraction of full scale
    double hazeLength = 20.0;          //!< px over which the glow decays upwards
    double readNoise = 0.008;          //!< σ, fraction of full scale
    double shotNoise = 0.015;          //!< σ at full scale, ∝ √signal
    int bits = 12;                     //!< data bits per pixel
    unsigned seed = 1;
};

class LabFootage
{
public:
    //- The inverse-distortion map for frames of `size` (the lens's imageSize)
    LabFootage(const LabFootageSettings& settings, cv::Size size);

    //- The camera's frame of a clean image (CV_32F in [0, 1], the ideal view of the
    //  wall plane at the lens's scale, pixel (0, 0) at the camera's), frame `index` at
    //  `time` [s]; the camera may be smaller than the clean image (an even size)
    cv::Mat frame(const cv::Mat& clean, long index, double time) const;

    //- A frame as the camera stores it: integer counts 0 … 2^bits − 1 in 16 bits
    cv::Mat counts(const cv::Mat& frame) const;

    //- The camera's frame size
    cv::Size size() const { return mapX_.size(); }

    //- The highest count
    double fullScale() const { return double((1 << settings_.bits) - 1); }

private:
    LabFootageSettings settings_;
    cv::Mat mapX_, mapY_;     //!< camera pixel -> ideal-image pixel
    cv::Mat gain_;            //!< uneven light
};

//- The row of the free surface in each column of a clean frame: the first row from
//  the top whose intensity, averaged over ±2 rows and columns, exceeds `level`
//  (rows() when none does)
std::vector<int> surfaceRows(const cv::Mat& clean, double level = 0.1);

} // namespace gf
