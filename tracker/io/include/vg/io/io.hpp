#pragma once
// Frame sources for the tracker, everything in one include.
#include "vg/io/frame_stamps.hpp"
#include "vg/io/grey.hpp"
#include "vg/io/image_sequence_grabber.hpp"
#include "vg/io/source_error.hpp"
#include "vg/io/source_node.hpp"
#include "vg/io/source_registry.hpp"
#include "vg/io/source_uri.hpp"
#include "vg/io/spots_grabber.hpp"
#include "vg/io/video_file_grabber.hpp"
