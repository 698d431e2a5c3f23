#pragma once
/// @file qcon.hpp  Umbrella header of libqcon: connectionist Q-learning after Lin's QCON.

#include <qcon/activation.hpp>
#include <qcon/agent_file.hpp>
#include <qcon/checkpoint_file.hpp>
#include <qcon/committee.hpp>
#include <qcon/environment.hpp>
#include <qcon/episode.hpp>
#include <qcon/error.hpp>
#include <qcon/learner.hpp>
#include <qcon/net.hpp>
#include <qcon/qcon_agent.hpp>
#include <qcon/random.hpp>
#include <qcon/replay.hpp>
#include <qcon/schedule.hpp>
#include <qcon/selection.hpp>
#include <qcon/tabular.hpp>
#include <qcon/trainer.hpp>
#include <qcon/transition.hpp>
#include <qcon/version.hpp>
