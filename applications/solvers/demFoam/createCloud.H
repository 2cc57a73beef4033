// SPDX-License-Identifier: GPL-3.0-or-later
const word cloudName(args.getOrDefault<word>("cloud", "particles"));

demCloud dem(mesh, cloudName);

settleControl settle(dem, mesh);
