// The display lists of what a view shows besides the backdrop: the carpet with its lines,
// the goals, plain walls, the ball, a NAO's body (in its team's jersey) and head, and the
// overview's marker of a robot. Each is compiled in the current context and returned by name.
#pragma once

#include "Representations/Configuration/FieldDimensions.h"
#include "Representations/Configuration/RobotDimensions.h"
#include "Simulator/Scene.h"

#include <GL/gl.h>

namespace tessera
{
constexpr float wallThickness = 0.05f; // m, of plain walls as drawn (a box room's walls are its photos)

/** Carpet and lines, flat on the ground; drawn unlit. */
GLuint compileField(const FieldDimensions& field);
/** Posts, crossbars and the nets' frames in the goals' colour. */
GLuint compileGoals(const FieldDimensions& field);
/** Boards standing on the ground just outside the walls' inner faces. */
GLuint compileWalls(const RoomWalls& walls);
/** The ball around its centre: orange, or white with black patches like a football's. */
GLuint compileBall(const FieldDimensions& field);
/** A NAO's body without the head in its torso frame (origin: hip centre), legs reaching the ground while it stands;
 * team 0 or 1. */
GLuint compileBody(float standHipHeight, const RobotDimensions& dimensions, int team);
/** The head in its own frame (origin: the neck joint). */
GLuint compileHead();
/** What the overview draws on the ground under a robot: a team-coloured arrow, x forward. */
GLuint compileMarker(int team);
} // namespace tessera
