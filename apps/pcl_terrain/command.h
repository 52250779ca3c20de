// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <CLI/CLI.hpp>

#include <vector>

namespace pcl_terrain::apps {

/** \brief Adds one subcommand (options and callback) to the `pcl_terrain` application. */
using CommandSetup = void (*)(CLI::App& app);

/** \brief Registers a subcommand; call it from a namespace-scope initializer of the command's file.
 * \return true, so that `const bool x_registered = registerCommand(&setupX);` compiles (a name of
 *         its own per command: a unity build compiles several command files as one unit).
 */
bool
registerCommand(CommandSetup setup);

/** \brief The registered subcommands, in registration order. */
const std::vector<CommandSetup>&
registeredCommands();

} // namespace pcl_terrain::apps
