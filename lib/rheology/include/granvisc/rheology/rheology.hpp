// granvisc rheology kernel: everything in one include.
#ifndef GRANVISC_RHEOLOGY_HPP
#define GRANVISC_RHEOLOGY_HPP
#include "barodesy.hpp"
#include "batch.hpp"
#include "constants.hpp"
#include "flow_rule.hpp"
#include "friction.hpp"
#include "lode.hpp"
#include "material.hpp"
#include "names.hpp"
#include "params.hpp"
#include "principal.hpp"
#include "registry.hpp"
#include "parameter.hpp"
#include "stress.hpp"
#include "surface_choice.hpp"
#include "tensor.hpp"
#include "viscosity.hpp"
#include "well_posedness.hpp"
#include "yield_surface.hpp"
#endif
