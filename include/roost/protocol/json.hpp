#pragma once
// A Perception as one JSON object (for roost-agent --decode and for logs). Keys appear only for what the
// message carried:
//   {"time": 1337.72,
//    "gameState": {"unum": 1, "team": "left", "scoreLeft": 0, "scoreRight": 0, "gameTime": 18.4,
//                  "playMode": "PlayOn"},
//    "hear": [{"team": "UTA", "time": 18.4, "self": false, "direction": 96.8, "message": "buqfnN#Gm0jsa"}],
//    "gyro": [x, y, z],                      deg/s
//    "accelerometer": [x, y, z],             m/s^2
//    "joints": {"hj1": -16.79, ...},         degrees, by perceptor name
//    "footForces": {"rf": {"center": [x, y, z], "force": [x, y, z]}},
//    "see": {"flags": {"F1R": [d, h, v]}, "goalPosts": {"G2R": [d, h, v]}, "ball": [d, h, v],
//            "players": [{"team": "UTB", "id": 7, "parts": {"head": [d, h, v], ...}}],
//            "lines": [[[d, h, v], [d, h, v]], ...],
//            "myPos": [x, y, z], "myOrien": deg, "ballPos": [x, y, z]}}
// Every [d, h, v] is polar: distance in m, horizontal and vertical angle in degrees.

#include <string>

#include "roost/protocol/perception.hpp"

namespace roost::protocol {

std::string perceptionToJson(const Perception& p);

}  // namespace roost::protocol
