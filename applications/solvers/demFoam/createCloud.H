const word cloudName(args.getOrDefault<word>("cloud", "particles"));

demCloud dem(mesh, cloudName);

settleControl settle(dem, mesh);
