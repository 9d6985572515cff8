// Umbrella header of the walls: the base class and every wall type.
#pragma once

#include "sim/Wall.h"
#include "sim/Wall_Box.h"
#include "sim/Wall_Cone.h"
#include "sim/Wall_Cylinders.h"
#include "sim/Wall_Gate.h"
#include "sim/Wall_Plate.h"
