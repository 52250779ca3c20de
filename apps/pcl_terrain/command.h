// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <CLI/CLI.hpp>

#include <map>
#include <string>

namespace pcl_terrain::apps {

/** \brief Adds one subcommand (options and callback) to the `pcl_terrain` application. */
using CommandSetup = void (*)(CLI::App& app);

/** \brief Registers subcommand `name`; call it from a namespace-scope initializer of the command's file.
 * \return true, so that `const bool x_registered = registerCommand("x", &setupX);` compiles (a name
 *         of its own per command: a unity build compiles several command files as one unit).
 */
bool
registerCommand(const std::string& name, CommandSetup setup);

/** \brief The registered subcommands by name: `--help` lists them in this order, whatever order the
 * linker ran their initializers in. */
const std::map<std::string, CommandSetup>&
registeredCommands();

} // namespace pcl_terrain::apps
